#include "control/speed_schedule.hpp"

#include <algorithm>
#include <array>

#include "common/units.hpp"

namespace divesim::control {

double pitch_limit_for_speed(double u) {
  struct Point {
    double speed, limit_deg;
  };
  // model.md §2.5.
  static constexpr std::array<Point, 4> table{{{0.5, 8.0}, {1.0, 15.0}, {1.5, 20.0}, {2.0, 25.0}}};
  constexpr double deg = common::kRadPerDeg;
  if (u <= table.front().speed) return table.front().limit_deg * deg;
  for (std::size_t i = 1; i < table.size(); ++i) {
    if (u <= table[i].speed) {
      const double s = (u - table[i - 1].speed) / (table[i].speed - table[i - 1].speed);
      return (table[i - 1].limit_deg + s * (table[i].limit_deg - table[i - 1].limit_deg)) * deg;
    }
  }
  return std::min(table.back().limit_deg, 30.0) * deg;
}

}  // namespace divesim::control
