// Pi and the degree/radian conversions: the one definition every layer uses (model keeps to
// std::numbers::pi, the same double, so that it depends on nothing).
#pragma once

#include <numbers>

namespace divesim::common {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;  // for scaling series and axes to degrees

constexpr double deg_to_rad(double deg) {
  return deg * kRadPerDeg;
}
constexpr double rad_to_deg(double rad) {
  return rad * kDegPerRad;
}

}  // namespace divesim::common
