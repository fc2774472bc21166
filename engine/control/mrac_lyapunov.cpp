#include "control/mrac_lyapunov.hpp"

#include <algorithm>
#include <cmath>

#include "control/lyapunov.hpp"

namespace divesim::control {

LyapunovMrac::LyapunovMrac() : BasicController("mrac_lyapunov") {
  auto& p = params();
  p.add("omega_m", "rad/s", "reference-model bandwidth (critically damped; 0.15-0.25 at 0.5 m/s)", 0.01, 5.0,
        &omega_m_);
  p.add("gamma_x1", "1/(rad^2 s)", "adaptation gain of k_x1 (feedback on theta)", 0.0, 1e5, &gamma_x1_);
  p.add("gamma_x2", "1/(rad^2 s)", "adaptation gain of k_x2 (feedback on q)", 0.0, 1e5, &gamma_x2_);
  p.add("gamma_r", "1/(rad^2 s)", "adaptation gain of k_r (feed-forward on the command)", 0.0, 1e5,
        &gamma_r_);
  p.add("dead_zone", "rad", "no adaptation while |e' P b| is below this (measurement noise)", 0.0, 1.0,
        &dead_zone_);
  p.add("gain_bound", "-", "projection: every gain stays in [-gain_bound, gain_bound]", 0.0, 1e4,
        &gain_bound_);
  p.add("freeze_when_saturated", "-", "1: no adaptation while the stern plane is saturated (anti-windup)",
        0.0, 1.0, &freeze_when_saturated_, ParamKind::Flag);
  command_limit_.add_parameters(p);

  auto& s = signal_table();
  s.add("r", "rad", "pitch command after the limit", &r_);
  s.add("theta_m", "rad", "reference-model pitch", &theta_m_);
  s.add("q_m", "rad/s", "reference-model pitch rate", &q_m_);
  s.add("e_theta", "rad", "pitch error theta - theta_m", &e_theta_);
  s.add("e_q", "rad/s", "rate error q - q_m", &e_q_);
  s.add("ePb", "rad", "adaptation driver e' P b", &e_pb_);
  s.add("V_e", "rad^2", "tracking part of the Lyapunov function, e' P e", &v_e_);
  s.add("k_x1", "-", "adaptive feedback gain on theta", &k_x1_);
  s.add("k_x2", "s", "adaptive feedback gain on q", &k_x2_);
  s.add("k_r", "-", "adaptive feed-forward gain on the command", &k_r_);
  s.add("u_tilde", "rad", "control u~ = -delta_s", &u_tilde_);
  s.add("adapting", "-", "1 while the gains adapt, 0 while frozen or inside the dead-zone", &adapting_);
  // The error from the reference model and the adaptive gains it drives.
  s.explain({"e_theta", "k_x1", "k_x2", "k_r"});
  s.flag("adapting");
  parameters_changed();
  reset();
}

void LyapunovMrac::parameters_changed() {
  reference_model_.set_omega(omega_m_);
  Eigen::MatrixXd a_m(2, 2);
  a_m << 0.0, 1.0, -omega_m_ * omega_m_, -2.0 * omega_m_;
  p_ = solve_lyapunov(a_m, Eigen::MatrixXd::Identity(2, 2));
  k_x1_ = std::clamp(k_x1_, -gain_bound_, gain_bound_);
  k_x2_ = std::clamp(k_x2_, -gain_bound_, gain_bound_);
  k_r_ = std::clamp(k_r_, -gain_bound_, gain_bound_);
}

void LyapunovMrac::reset() {
  reference_model_.reset();
  k_x1_ = k_x2_ = k_r_ = 0.0;  // k(0) = 0: nothing known about the plant
  initialised_ = false;
  r_ = theta_m_ = q_m_ = e_theta_ = e_q_ = e_pb_ = v_e_ = u_tilde_ = adapting_ = 0.0;
}

Output LyapunovMrac::update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb,
                            double dt) {
  const double limit = command_limit_.limit(m.u);
  r_ = std::clamp(ref.theta, -limit, limit);
  if (!initialised_) {
    reference_model_.reset(m.theta);
    initialised_ = true;
  }
  theta_m_ = reference_model_.y();
  q_m_ = reference_model_.y_dot();
  const Eigen::Vector2d e(m.theta - theta_m_, m.q - q_m_);
  e_theta_ = e[0];
  e_q_ = e[1];
  e_pb_ = e.dot(p_.col(1));  // e' P b with b = [0, 1]
  v_e_ = e.dot(p_ * e);

  const bool frozen = freeze_when_saturated_ != 0.0 && fb.stern_saturated;
  const bool adapting = !frozen && std::abs(e_pb_) > dead_zone_;
  adapting_ = adapting ? 1.0 : 0.0;
  if (adapting) {
    const auto project = [this](double k) { return std::clamp(k, -gain_bound_, gain_bound_); };
    k_x1_ = project(k_x1_ - dt * gamma_x1_ * m.theta * e_pb_);
    k_x2_ = project(k_x2_ - dt * gamma_x2_ * m.q * e_pb_);
    k_r_ = project(k_r_ - dt * gamma_r_ * r_ * e_pb_);
  }
  u_tilde_ = k_x1_ * m.theta + k_x2_ * m.q + k_r_ * r_;

  reference_model_.step(r_, dt);

  Output out;
  out.stern = -u_tilde_;
  out.theta_cmd = r_;
  return out;
}

}  // namespace divesim::control
