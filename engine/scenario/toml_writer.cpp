#include "scenario/toml_writer.hpp"

#include "common/json_string.hpp"
#include "common/number_format.hpp"

namespace divesim::scenario {

std::string toml_quote(std::string_view s) {
  // A TOML basic string takes the escapes of a JSON string (\b \t \n \f \r \" \\ \uXXXX), and
  // wants DEL escaped as well, which JSON lets through.
  const std::string json = common::json_string(s);
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '\x7f') {
      out += "\\u007f";
    } else {
      out += c;
    }
  }
  return out;
}

void TomlWriter::comment(std::string_view text) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string_view line = text.substr(start, end == std::string_view::npos ? text.npos : end - start);
    text_ += line.empty() ? "#\n" : "# " + std::string(line) + "\n";
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
}

void TomlWriter::table(std::string_view name) {
  text_ += "\n[" + std::string(name) + "]\n";
}

void TomlWriter::array_table(std::string_view name) {
  text_ += "\n[[" + std::string(name) + "]]\n";
}

void TomlWriter::raw(std::string_view key, std::string_view toml_value) {
  text_ += std::string(key) + " = " + std::string(toml_value) + "\n";
}

void TomlWriter::number(std::string_view key, double value) {
  // TOML spells the non-finite values "nan" and "inf" too; a float needs a '.' or an exponent only
  // to stay a float, which the readers do not require (integers are accepted as numbers).
  raw(key, common::format_number(value));
}

void TomlWriter::integer(std::string_view key, std::int64_t value) {
  raw(key, std::to_string(value));
}

void TomlWriter::string(std::string_view key, std::string_view value) {
  raw(key, toml_quote(value));
}

void TomlWriter::boolean(std::string_view key, bool value) {
  raw(key, value ? "true" : "false");
}

void TomlWriter::vec3(std::string_view key, const model::Vec3& value) {
  std::string text = "[";
  text += common::format_number(value.x()) + ", " + common::format_number(value.y()) + ", " +
          common::format_number(value.z()) + "]";
  raw(key, text);
}

}  // namespace divesim::scenario
