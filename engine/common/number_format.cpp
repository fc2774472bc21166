#include "common/number_format.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "common/units.hpp"

namespace divesim::common {

void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";  // to_chars would write "-nan" for a negative NaN
    return;
  }
  char buf[64];  // shortest round-trip form; "inf" and "-inf" for the infinities
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

std::string format_number(double v) {
  std::string out;
  append_number(out, v);
  return out;
}

std::optional<double> parse_number(std::string_view text) {
  double v = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars rejects a leading '+'
  const auto res = std::from_chars(first, last, v);
  if (res.ec != std::errc{} || res.ptr != last || first == last) return std::nullopt;
  return v;
}

std::string format_degrees_exact(double rad) {
  if (!std::isfinite(rad)) return format_number(rad);
  // The degree value the user wrote maps to rad, and it lies within a few ulps of rad * 180 / pi;
  // search outward from there for the shortest text that maps back exactly.
  const double guess = rad_to_deg(rad);
  std::string best;
  double below = guess, above = guess;
  for (int step = 0; step < 64; ++step) {
    for (double candidate : {below, above}) {
      const std::string text = format_number(candidate);
      const auto back = parse_number(text);
      if (back && deg_to_rad(*back) == rad && (best.empty() || text.size() < best.size())) best = text;
    }
    below = std::nextafter(below, -INFINITY);
    above = std::nextafter(above, INFINITY);
  }
  // No decimal degree value maps exactly (rad did not come from degrees): keep the closest one.
  return best.empty() ? format_number(guess) : best;
}

}  // namespace divesim::common
