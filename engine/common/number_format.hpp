// Numbers as text that reads back to the same double, so files written by DiveSim (telemetry,
// resolved scenarios) compare byte for byte between runs and parse back without loss.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace divesim::common {

// Shortest text that parses back to exactly v (std::to_chars); "nan", "inf", "-inf" for non-finite.
std::string format_number(double v);
// Appends format_number(v) to out without a temporary string (the telemetry writer's inner loop).
void append_number(std::string& out, double v);

// Degrees for an angle held in radians, chosen so that parse(text) * pi / 180 == rad exactly: a
// scenario written back to TOML in degrees reloads to the same radians and reruns byte-identically.
std::string format_degrees_exact(double rad);

// Parses the whole of text as a double (std::from_chars, also "nan"/"inf"); nullopt otherwise.
std::optional<double> parse_number(std::string_view text);

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Appends ",value" to a CSV line (GCC 12 warns falsely (-Wrestrict, bug 105329) about
// "literal" + std::string).
inline void append_csv_field(std::string& out, std::string_view value) {
  out += ',';
  out += value;
}

}  // namespace divesim::common
