#include "render/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace divesim::render {

AxisTicks nice_ticks(double lo, double hi, int target_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = std::max(std::abs(lo) * 0.1, 1.0);
    lo -= pad;
    hi += pad;
  }
  const int intervals = std::max(target_count, 1);
  const double raw = (hi - lo) / intervals;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude * 10.0;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * magnitude >= raw * 0.999) {
      step = m * magnitude;
      break;
    }
  }
  AxisTicks ticks;
  ticks.step = step;
  ticks.lo = std::floor(lo / step + 1e-9) * step;
  ticks.hi = std::ceil(hi / step - 1e-9) * step;
  const auto count = static_cast<int>(std::lround((ticks.hi - ticks.lo) / step));
  for (int i = 0; i <= count; ++i) ticks.values.push_back(ticks.lo + i * step);
  return ticks;
}

std::string format_tick(double value, double step) {
  int decimals = 0;
  for (double s = step; decimals < 6 && std::abs(s - std::round(s)) > 1e-6 * std::max(1.0, std::abs(s));
       s *= 10.0) {
    ++decimals;
  }
  if (std::abs(value) < step * 1e-6) value = 0.0;
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

}  // namespace divesim::render
