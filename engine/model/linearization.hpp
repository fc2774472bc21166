// Linearisation of a vehicle's implemented force model (VehicleModel::acceleration) about a trim:
// straight, level flight at surge speed U, by central differences, so it tests the code, not a
// retyped formula. The trim itself is found from the same model (Newton on nu_dot = 0).
//
// The surge speed is held at U (the speed hold's job), so the dive plane [w q theta z] and the
// lateral plane [v p r phi] are linearised each on its own; at a trim with roll and sideslip zero
// they do not couple to first order.
#pragma once

#include <array>
#include <string>

#include "model/transfer_function.hpp"
#include "model/vehicle_model.hpp"

namespace divesim::model {

// Straight, level flight: nu_dot = 0 with p = q = r = 0 and z_dot = 0.
struct Trim {
  double speed = 0.0;      // surge u [m/s]
  double depth = 0.0;      // z [m] (no model here depends on it; kept for the state)
  ActuatorState act;       // thrust or propeller_rpm, stern and rudder at trim
  double pitch = 0.0;      // theta [rad]
  double roll = 0.0;       // phi [rad]
  double heave = 0.0;      // w [m/s]: u tan(theta) for level flight
  double sway = 0.0;       // v [m/s]
  double residual = 0.0;   // |nu_dot| left at the solution
  bool converged = false;  // residual below 1e-9
  Vec6 eta() const;
  Vec6 nu() const;
};

// What drives the vehicle forward: a thrust [N] (ActuatorState::thrust) or a propeller's shaft
// speed [rpm] (ActuatorState::propeller_rpm).
enum class Propulsion { Thrust, Rpm };

// Newton's method (damped least squares, so a model with no lateral derivatives still solves) on
// the six components of nu_dot in the unknowns propulsion, stern, theta, rudder, phi and v, from a
// propulsion found by bisection on u_dot at zero fins. propulsion_max bounds that bisection.
Trim find_trim(const VehicleModel& model, double speed, double depth, Propulsion propulsion,
               double propulsion_max);

// x_dot = A x + B delta_s with x = [w, q, theta, z].
struct DivePlaneLinear {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
};

DivePlaneLinear linearize_dive_plane(const VehicleModel& model, const Trim& trim);
// About straight, level flight at u = speed with every actuator at zero (a neutrally buoyant vehicle's
// trim but for the thrust, which the dive plane does not see).
DivePlaneLinear linearize_dive_plane(const VehicleModel& model, double speed);

// x_dot = A x + B delta_r with x = [v, p, r, phi].
struct LateralLinear {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
};

LateralLinear linearize_lateral(const VehicleModel& model, const Trim& trim);

// theta/delta_s, z/delta_s of the dive plane and r/delta_r of the lateral plane.
TransferFunction stern_to_pitch(const DivePlaneLinear& lin);
TransferFunction stern_to_depth(const DivePlaneLinear& lin);
TransferFunction rudder_to_yaw_rate(const LateralLinear& lin);

// theta/delta_s = (b1 s + b0) / (s^3 + a2 s^2 + a1 s + a0) of the [w q theta] subsystem.
struct PitchTransferFunction {
  double b1, b0, a2, a1, a0;
  double dc_gain() const { return b0 / a0; }
  std::array<double, 3> poles_real() const;  // real parts of the three poles, sorted ascending
};

PitchTransferFunction pitch_transfer_function(const DivePlaneLinear& lin);

}  // namespace divesim::model
