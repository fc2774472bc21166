// Lyapunov-rule model-reference adaptive pitch control (model.md §3a; Ioannou & Sun 1996,
// Lavretsky & Wise 2013). With x = [theta, q] and u~ = -delta_s (positive plant gain b2):
//   reference model  x_m' = A_m x_m + b_m r,  A_m = [[0, 1], [-omega_m^2, -2 omega_m]], b_m = [0, omega_m^2]
//   control          u~ = k_x' x + k_r r,  e = x - x_m
//   laws             k_x' = -Gamma_x x (e' P b),  k_r' = -gamma_r r (e' P b),  b = [0, 1]
// with P the solution of A_m' P + P A_m = -I (solved whenever omega_m changes), a dead-zone on
// |e' P b| against measurement noise, projection of every gain onto [-gain_bound, gain_bound], and
// adaptation frozen while the actuator is saturated. V = e'Pe + b2 (k~' Gamma^-1 k~ + k~_r^2/gamma_r)
// gives V' = -e'e; the heave coupling acts as a disturbance. A pitch (inner-loop) controller.
#pragma once

#include <Eigen/Dense>

#include "control/basic_controller.hpp"
#include "control/pitch_command_limit.hpp"
#include "control/second_order_filter.hpp"

namespace divesim::control {

class LyapunovMrac final : public BasicController {
 public:
  LyapunovMrac();

  void reset() override;
  Output update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) override;

  const Eigen::Matrix2d& lyapunov_matrix() const { return p_; }

 private:
  void parameters_changed() override;

  // Parameters.
  double omega_m_ = 0.2;
  double gamma_x1_ = 20.0, gamma_x2_ = 20.0, gamma_r_ = 20.0;
  double dead_zone_ = 1e-3;
  double gain_bound_ = 100.0;
  double freeze_when_saturated_ = 1.0;
  PitchCommandLimit command_limit_;

  // State.
  Eigen::Matrix2d p_ = Eigen::Matrix2d::Identity();
  CriticallyDampedFilter reference_model_;  // theta_m, q_m = theta_m_dot
  double k_x1_ = 0, k_x2_ = 0, k_r_ = 0;
  bool initialised_ = false;

  // Signals.
  double r_ = 0, theta_m_ = 0, q_m_ = 0, e_theta_ = 0, e_q_ = 0, e_pb_ = 0, v_e_ = 0;
  double u_tilde_ = 0, adapting_ = 0;
};

}  // namespace divesim::control
