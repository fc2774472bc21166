// Linear-algebra aliases and the plain state types shared by every engine module.
// Conventions (docs/model.md §2.1): NED earth frame (z down, depth = z), body frame x forward,
// y starboard, z down, theta > 0 nose up, SI units, angles in radians.
#pragma once

#include <Eigen/Dense>

namespace divesim::model {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Generalised position eta = [x y z phi theta psi] (NED, Euler zyx) and body velocity
// nu = [u v w p q r].
struct RigidState {
  Vec6 eta = Vec6::Zero();
  Vec6 nu = Vec6::Zero();
  bool operator==(const RigidState&) const = default;
};

// What the actuators apply to the water this instant (after limits, rate limits and lag).
struct ActuatorState {
  double stern = 0.0;   // stern-plane angle delta_s [rad]; positive trailing edge down -> dive
  double rudder = 0.0;  // rudder angle delta_r [rad]; positive -> Y > 0, N < 0 (turn to port)
  double thrust = 0.0;  // total propeller thrust along body x [N] (thrust-driven models: INFANTE)
  // Propeller shaft speed [rpm] for models that compute thrust and torque from a propeller curve
  // (ComponentBuildup: REMUS 100); the thrust-driven models ignore it, as those ignore thrust.
  double propeller_rpm = 0.0;
};

// The water the hull moves through at this instant. All hydrodynamic and fin terms use the velocity
// relative to it (nu_r = nu - nu_c, docs/model.md §2.2).
struct Flow {
  Vec3 current_ned = Vec3::Zero();        // current velocity in NED [m/s]
  Vec3 current_accel_ned = Vec3::Zero();  // its time derivative in NED [m/s^2] (added-mass inertia)
  // Equivalent rotation of the water about the CG in the body frame [rad/s]: the along-hull gradient
  // of wave orbital velocities seen by the strip model (angular part of nu_c). Zero for uniform currents.
  Vec3 rotation_body = Vec3::Zero();
  // Extra body-frame wrench [N, N m]: wave excitation (Froude-Krylov and added-mass inertia of the
  // orbital acceleration). Wave accelerations go here only, never into current_accel_ned, so the
  // added-mass inertia of the water is not counted twice.
  Vec6 external_wrench = Vec6::Zero();
};

}  // namespace divesim::model
