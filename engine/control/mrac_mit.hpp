// Model-reference adaptive pitch control with the MIT rule (model.md §3a; Astrom & Wittenmark,
// Adaptive Control, 2nd ed., ch. 5), the corrected form of the thesis' eqs. 3.8-3.16:
//   * the plant input is u~ = -delta_s, so the pitch plant gain is positive;
//   * reference model theta_m = omega_m^2 / (s + omega_m)^2 theta_c (the thesis' 7.29/(s - 2.7)^2
//     is unstable);
//   * control u~ = vartheta1 theta_c - vartheta2 theta - vartheta3 q, error e = theta - theta_m;
//   * sensitivities phi = G_m [theta_c, -theta, -q], G_m the reference-model filter;
//   * update vartheta_dot = -gamma phi e (MIT), or -gamma phi e / (alpha + phi'phi) (normalised MIT,
//     which removes the adaptation speed's dependence on the command amplitude squared);
//   * projection onto vartheta1, vartheta2 in [0, vartheta12_max], vartheta3 in [0, vartheta3_max];
//   * adaptation frozen while the actuator reports saturation (anti-windup).
// 11 states: theta_m, theta_m_dot, three 2-state sensitivity filters and vartheta.
// A pitch (inner-loop) controller: it reads Reference::theta and fills Output::stern.
#pragma once

#include <array>

#include "control/basic_controller.hpp"
#include "control/pitch_command_limit.hpp"
#include "control/second_order_filter.hpp"

namespace divesim::control {

enum class MitRule { Plain, Normalised };

class MitMrac final : public BasicController {
 public:
  // name: the registry name ("mrac_mit" or "mrac_normalised").
  MitMrac(std::string name, MitRule rule);

  void reset() override;
  Output update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) override;

  MitRule rule() const { return rule_; }
  const std::array<double, 3>& vartheta() const { return vartheta_; }

 private:
  void parameters_changed() override;

  MitRule rule_;
  // Parameters.
  double gamma_;
  double alpha_ = 1e-4;
  double omega_m_ = 0.2;
  std::array<double, 3> vartheta0_{1.0, 1.0, 2.0};
  double vartheta12_max_ = 200.0;
  double vartheta3_max_ = 400.0;
  double freeze_when_saturated_ = 1.0;
  PitchCommandLimit command_limit_;

  // State.
  CriticallyDampedFilter reference_model_;
  std::array<CriticallyDampedFilter, 3> sensitivity_;  // G_m theta_c, G_m theta, G_m q
  std::array<double, 3> vartheta_{};
  bool initialised_ = false;

  // Signals (values of the last update).
  double theta_c_ = 0, theta_m_ = 0, theta_m_dot_ = 0, error_ = 0;
  std::array<double, 3> phi_{};
  double u_tilde_ = 0, adapting_ = 0;
};

}  // namespace divesim::control
