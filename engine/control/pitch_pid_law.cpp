#include "control/pitch_pid_law.hpp"

#include <cmath>

namespace divesim::control {

void PitchPidLaw::add_parameters(ParameterTable& t) {
  t.add("K_p", "-", "pitch proportional gain (at u_ref): delta_s per rad of theta - theta_d", 0.0, 100.0,
        &K_p);
  t.add("K_d", "s", "pitch-rate gain (at u_ref): delta_s per rad/s of q", 0.0, 200.0, &K_d);
  t.add("K_i", "1/s", "pitch integral gain (at u_ref)", 0.0, 50.0, &K_i);
  t.add("schedule_gains", "-", "1: scale K_p, K_d, K_i by (u_ref/u)^2", 0.0, 1.0, &schedule, ParamKind::Flag);
  t.add("u_ref", "m/s", "speed at which K_p, K_d, K_i apply", 0.05, 10.0, &u_ref);
  t.add("BG_B", "N m/rad", "model: hydrostatic pitch stiffness for the feed-forward", 0.0, 1e5, &BG_B);
  t.add("M_ds", "kg", "model: fin moment per u^2 delta_s for the feed-forward (negative)", -1e5, -1.0, &M_ds);
}

double PitchPidLaw::update(double theta, double q, double theta_d, double u, bool saturated, double dt) {
  scale_ = schedule != 0.0 ? (u_ref / u) * (u_ref / u) : 1.0;
  error_ = theta - theta_d;
  if (!saturated) integral_ += error_ * dt;
  feedforward_ = BG_B * std::sin(theta_d) / (M_ds * u * u);
  return scale_ * (K_p * error_ + K_d * q + K_i * integral_) + feedforward_;
}

}  // namespace divesim::control
