// Axis ticks at "nice" numbers (1, 2, 2.5, 5 x 10^k), shared by the HUD strip charts and the figures.
#pragma once

#include <string>
#include <vector>

namespace divesim::render {

struct AxisTicks {
  double lo = 0.0, hi = 1.0;  // the axis range, widened outward to whole steps
  double step = 0.2;
  std::vector<double> values;  // tick positions, lo..hi inclusive
};

// Ticks covering [lo, hi] with about target_count intervals. A degenerate range (lo == hi, or not finite)
// is widened around its value so an axis can always be drawn.
AxisTicks nice_ticks(double lo, double hi, int target_count);

// Tick label with as many decimals as the step needs ("0.25", "10", "-2.5"), and "0" rather than "-0".
std::string format_tick(double value, double step);

}  // namespace divesim::render
