#include "scenario/toml_writer.hpp"

#include <cstdio>

#include "common/number_format.hpp"

namespace divesim::scenario {

std::string toml_quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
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

void TomlWriter::table(std::string_view name) { text_ += "\n[" + std::string(name) + "]\n"; }

void TomlWriter::array_table(std::string_view name) { text_ += "\n[[" + std::string(name) + "]]\n"; }

void TomlWriter::raw(std::string_view key, std::string_view toml_value) {
  text_ += std::string(key) + " = " + std::string(toml_value) + "\n";
}

void TomlWriter::number(std::string_view key, double value) {
  // TOML spells the non-finite values "nan" and "inf" too; a float needs a '.' or an exponent only
  // to stay a float, which the readers do not require (integers are accepted as numbers).
  raw(key, common::format_number(value));
}

void TomlWriter::integer(std::string_view key, std::int64_t value) { raw(key, std::to_string(value)); }

void TomlWriter::string(std::string_view key, std::string_view value) { raw(key, toml_quote(value)); }

void TomlWriter::boolean(std::string_view key, bool value) { raw(key, value ? "true" : "false"); }

void TomlWriter::vec3(std::string_view key, const model::Vec3& value) {
  std::string text = "[";
  text += common::format_number(value.x()) + ", " + common::format_number(value.y()) + ", " + common::format_number(value.z()) + "]";
  raw(key, text);
}

}  // namespace divesim::scenario
