// Writes TOML that DiveSim's own readers load back exactly: numbers in shortest round-trip form,
// strings escaped, one key per line. Used for the resolved copy of a scenario beside its results.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "model/types.hpp"

namespace divesim::scenario {

class TomlWriter {
 public:
  void comment(std::string_view text);      // "# text" (one line per '\n' in text)
  void table(std::string_view name);        // "[name]", preceded by a blank line
  void array_table(std::string_view name);  // "[[name]]"
  void number(std::string_view key, double value);
  void integer(std::string_view key, std::int64_t value);
  void string(std::string_view key, std::string_view value);
  void boolean(std::string_view key, bool value);
  void vec3(std::string_view key, const model::Vec3& value);
  // A value already formatted as TOML (e.g. format_degrees_exact); written as is.
  void raw(std::string_view key, std::string_view toml_value);

  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// A TOML basic string literal with quotes and escapes.
std::string toml_quote(std::string_view s);

}  // namespace divesim::scenario
