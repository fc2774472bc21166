// Cascade PID depth autopilot by successive loop closure (model.md §3d; structure of MSS
// SIMremus100.m and PythonVehicleSimulator remus100.py, gains for INFANTE):
//   prefilter   z_f = omega_n^2/(s + omega_n)^2 z_d
//   outer PI    theta_d = -sat(K_pz e_z + K_iz int e_z, theta_max(u)),  e_z = z_f - z,
//               conditional integration: the integral only grows while it does not push a
//               saturated theta_d further and the stern plane is not saturated
//   inner PID   PitchPidLaw (K_p, K_d, K_i scheduled with (u_ref/u)^2, hydrostatic feed-forward)
//   K_pz goes linearly from K_pz (at <= 0.5 m/s) to K_pz_fast (at >= 1 m/s).
// A depth controller that computes delta_s directly.
#pragma once

#include "control/basic_controller.hpp"
#include "control/pitch_command_limit.hpp"
#include "control/pitch_pid_law.hpp"
#include "control/second_order_filter.hpp"

namespace divesim::control {

class PidDepth final : public BasicController {
 public:
  PidDepth();

  void reset() override;
  Output update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) override;

  double depth_integral() const { return depth_integral_; }
  double pitch_integral() const { return inner_.integral(); }

 private:
  void parameters_changed() override;

  double prefilter_omega_ = 0.05;  // [rad/s]; 0 = use the reference as given
  double K_pz_ = 0.06;             // [rad/m]
  double K_pz_fast_ = 0.1;         // [rad/m]
  double K_iz_ = 5e-4;             // [rad/(m s)]
  PitchCommandLimit command_limit_;
  PitchPidLaw inner_;

  CriticallyDampedFilter prefilter_;
  bool initialised_ = false;
  double depth_integral_ = 0.0;

  // Signals.
  double z_f_ = 0, e_z_ = 0, theta_d_ = 0, outer_saturated_ = 0, delta_s_ = 0;
};

}  // namespace divesim::control
