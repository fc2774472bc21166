// Constants and poses the environment tests share.
#pragma once

#include <numbers>

#include "common/units.hpp"
#include "model/types.hpp"

namespace divesim::world::test_support {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kG = 9.81;  // [m/s^2]

// NED position and attitude (roll 0) as the 6-vector the environment takes.
inline model::Vec6 pose(double x, double y, double z, double theta = 0.0, double psi = 0.0) {
  model::Vec6 eta;
  eta << x, y, z, 0.0, theta, psi;
  return eta;
}

}  // namespace divesim::world::test_support
