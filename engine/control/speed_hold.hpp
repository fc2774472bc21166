// Surge-speed hold for closed-loop runs (not a depth controller): PI on the surge speed with the
// quadratic-drag feed-forward, within the thrust limits,
//   T = -X_uu u_d|u_d| + K_p (u_d - u) + K_i int(u_d - u),  clamped to [thrust_min, thrust_max],
// with conditional integration: the integral only runs within integral_band of the set point (the
// feed-forward and the P term do the transient; integrating it would only cause overshoot) and
// not while the thrust is clamped in the direction it would push. At 0.5 m/s the feed-forward
// alone is 8.85 N (model.md §2.3). Default gains for INFANTE's m - X_udot = 2376 kg: 0.5 -> 1 m/s
// within 2 % in about 30 s without overshoot, even with 20 % error in X_uu.
#pragma once

#include <vector>

#include "control/parameter_table.hpp"

namespace divesim::control {

class SpeedHold {
 public:
  SpeedHold();
  SpeedHold(const SpeedHold&) = delete;
  SpeedHold& operator=(const SpeedHold&) = delete;

  void reset();
  // Thrust command [N] for the speed reference u_d and measured surge speed u [m/s].
  double update(double u_d, double u, double dt);

  std::vector<ParamInfo> parameters() const { return params_.infos(); }
  double get(std::string_view name) const { return params_.get(name); }
  void set(std::string_view name, double value);  // throws std::invalid_argument like Controller::set
  std::vector<SignalInfo> signals() const { return signals_.infos(); }
  void signal_values(std::span<double> out) const { signals_.values(out); }

  double thrust_min() const { return thrust_min_; }
  double thrust_max() const { return thrust_max_; }

 private:
  double K_p_ = 400.0;         // [N/(m/s)]
  double K_i_ = 10.0;          // [N/m]
  double band_ = 0.05;         // [m/s]
  double X_uu_ = -35.4;        // [kg/m]
  double thrust_min_ = 0.0;    // [N]
  double thrust_max_ = 200.0;  // [N]
  ParameterTable params_{"speed_hold"};
  SignalTable signals_;

  double integral_ = 0, error_ = 0, feedforward_ = 0, thrust_ = 0, clamped_ = 0;
};

// Surge-speed hold of vehicles whose propeller is commanded in rpm (component build-up models): PI on
// the surge speed around the steady-state shaft speed,
//   n = rpm_per_speed u_d + K_p (u_d - u) + K_i int(u_d - u),  clamped to [rpm_min, rpm_max],
// with the same conditional integration as SpeedHold. The feed-forward is linear in u_d because
// propeller thrust and hull drag both grow about as the square of their speeds; the closed-loop
// source sets rpm_per_speed from the vehicle model at the reference speed (sim/closed_loop_source.hpp)
// so that the integral only trims. Default gains for REMUS 100 (33 kg with added mass, about
// 0.05 N of thrust per rpm at 1.5 m/s): 1 -> 1.5 m/s within 2 % in a few seconds.
class PropellerSpeedHold {
 public:
  PropellerSpeedHold();
  PropellerSpeedHold(const PropellerSpeedHold&) = delete;
  PropellerSpeedHold& operator=(const PropellerSpeedHold&) = delete;

  void reset();
  // Shaft-speed command [rpm] for the speed reference u_d and measured surge speed u [m/s].
  double update(double u_d, double u, double dt);

  std::vector<ParamInfo> parameters() const { return params_.infos(); }
  double get(std::string_view name) const { return params_.get(name); }
  void set(std::string_view name, double value);  // throws std::invalid_argument like Controller::set
  std::vector<SignalInfo> signals() const { return signals_.infos(); }
  void signal_values(std::span<double> out) const { signals_.values(out); }

 private:
  double K_p_ = 300.0;            // [rpm/(m/s)]
  double K_i_ = 30.0;             // [rpm/m]
  double band_ = 0.05;            // [m/s]
  double rpm_per_speed_ = 560.0;  // [rpm/(m/s)]
  double rpm_min_ = 0.0;          // [rpm]
  double rpm_max_ = 1525.0;       // [rpm]
  ParameterTable params_{"speed_hold"};
  SignalTable signals_;

  double integral_ = 0, error_ = 0, feedforward_ = 0, rpm_ = 0, clamped_ = 0;
};

}  // namespace divesim::control
