#include "common/number_format.hpp"
#include "common/units.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace divesim::common {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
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
