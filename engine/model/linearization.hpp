// Dive-plane linearisation of the implemented equations about straight level flight at speed U,
// by central differences of Hydrodynamics::acceleration (so it tests the code, not a retyped formula).
#pragma once

#include <array>

#include "model/hydrodynamics.hpp"

namespace divesim::model {

// x_dot = A x + B delta_s with x = [w, q, theta, z].
struct DivePlaneLinear {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
};

DivePlaneLinear linearize_dive_plane(const Hydrodynamics& hydro, double speed);

// theta/delta_s = (b1 s + b0) / (s^3 + a2 s^2 + a1 s + a0) of the [w q theta] subsystem.
struct PitchTransferFunction {
  double b1, b0, a2, a1, a0;
  double dc_gain() const { return b0 / a0; }
  std::array<double, 3> poles_real() const;  // real parts of the three poles, sorted ascending
};

PitchTransferFunction pitch_transfer_function(const DivePlaneLinear& lin);

}  // namespace divesim::model
