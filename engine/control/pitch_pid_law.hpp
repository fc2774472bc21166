// The inner (pitch) loop of the cascade PID autopilot (model.md §3d), shared by the "pid" depth
// controller and the stand-alone "pitch_pid" inner loop:
//   delta_s = s (K_p (theta - theta_d) + K_d q + K_i int(theta - theta_d)) + BG_B sin(theta_d)/(M_ds u^2)
// with s = (u_ref/u)^2 when gain scheduling is on (the fin moment grows with u^2) and the last term
// the hydrostatic feed-forward that holds theta_d against the restoring moment. The integrator is
// frozen while the actuator is saturated (anti-windup).
#pragma once

#include "control/parameter_table.hpp"

namespace divesim::control {

class PitchPidLaw {
 public:
  double K_p = 3.0;       // [-] (rad/rad) at u_ref
  double K_d = 4.0;       // [s] at u_ref
  double K_i = 0.3;       // [1/s] at u_ref
  double schedule = 1.0;  // flag: scale K_p, K_d, K_i by (u_ref/u)^2
  double u_ref = 0.5;     // speed the gains are given for [m/s]
  double BG_B = 897.8;    // model: hydrostatic pitch stiffness [N m/rad]
  double M_ds = -791.3;   // model: fin moment per u^2 delta_s [kg]

  void add_parameters(ParameterTable& table);
  void reset() { integral_ = 0.0; }
  // Stern-plane command [rad] for pitch command theta_d at speed u (already clamped to >= the
  // minimum control speed); integrates unless saturated.
  double update(double theta, double q, double theta_d, double u, bool saturated, double dt);

  // Last values, for the signal tables.
  const double& integral() const { return integral_; }
  const double& error() const { return error_; }
  const double& feedforward() const { return feedforward_; }
  const double& gain_scale() const { return scale_; }

 private:
  double integral_ = 0.0, error_ = 0.0, feedforward_ = 0.0, scale_ = 1.0;
};

}  // namespace divesim::control
