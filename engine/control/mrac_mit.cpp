#include "control/mrac_mit.hpp"

#include <algorithm>

namespace divesim::control {

MitMrac::MitMrac(std::string name, MitRule rule)
    : BasicController(std::move(name)), rule_(rule), gamma_(rule == MitRule::Plain ? 300.0 : 0.5) {
  auto& p = params();
  if (rule_ == MitRule::Plain) {
    // [D-sim] gamma = 300: worst error after 50 s 29 % (1 deg), 5 % (2 deg), 22 % (5 deg); the
    // adaptation speed scales with the command amplitude squared.
    p.add("gamma", "1/(rad^2 s)", "MIT-rule adaptation gain", 0.0, 1e5, &gamma_);
  } else {
    // [D-sim] gamma >= 5 oscillates, gamma = 20 diverges.
    p.add("gamma", "1/s", "normalised MIT-rule adaptation gain", 0.0, 100.0, &gamma_);
    p.add("alpha", "rad^2", "normalisation floor: vartheta_dot = -gamma phi e / (alpha + phi'phi)", 1e-12,
          10.0, &alpha_);
  }
  p.add("omega_m", "rad/s", "reference-model bandwidth, omega_m^2/(s + omega_m)^2 (0.15-0.25 at 0.5 m/s)",
        0.01, 5.0, &omega_m_);
  p.add("vartheta1_0", "-", "initial feed-forward gain on theta_c", 0.0, 200.0, &vartheta0_[0]);
  p.add("vartheta2_0", "-", "initial feedback gain on theta", 0.0, 200.0, &vartheta0_[1]);
  p.add("vartheta3_0", "s", "initial feedback gain on q", 0.0, 400.0, &vartheta0_[2]);
  p.add("vartheta12_max", "-", "projection: vartheta1, vartheta2 in [0, vartheta12_max]", 0.0, 1e4,
        &vartheta12_max_);
  p.add("vartheta3_max", "s", "projection: vartheta3 in [0, vartheta3_max]", 0.0, 1e4, &vartheta3_max_);
  p.add("freeze_when_saturated", "-", "1: no adaptation while the stern plane is saturated (anti-windup)",
        0.0, 1.0, &freeze_when_saturated_, ParamKind::Flag);
  command_limit_.add_parameters(p);

  auto& s = signal_table();
  s.add("theta_c", "rad", "pitch command after the limit", &theta_c_);
  s.add("theta_m", "rad", "reference-model pitch", &theta_m_);
  s.add("theta_m_dot", "rad/s", "reference-model pitch rate", &theta_m_dot_);
  s.add("e", "rad", "model-following error theta - theta_m", &error_);
  s.add("vartheta1", "-", "adaptive feed-forward gain on theta_c", &vartheta_[0]);
  s.add("vartheta2", "-", "adaptive feedback gain on theta", &vartheta_[1]);
  s.add("vartheta3", "s", "adaptive feedback gain on q", &vartheta_[2]);
  s.add("phi1", "rad", "sensitivity G_m theta_c", &phi_[0]);
  s.add("phi2", "rad", "sensitivity -G_m theta", &phi_[1]);
  s.add("phi3", "rad/s", "sensitivity -G_m q", &phi_[2]);
  s.add("u_tilde", "rad", "control u~ = -delta_s", &u_tilde_);
  s.add("adapting", "-", "1 while the parameters adapt, 0 while frozen", &adapting_);
  // The model-following error and the adaptive gains.
  s.explain({"e", "vartheta1", "vartheta2", "vartheta3"});
  s.flag("adapting");
  reset();
}

void MitMrac::parameters_changed() {
  reference_model_.set_omega(omega_m_);
  for (auto& f : sensitivity_) f.set_omega(omega_m_);
  for (std::size_t i = 0; i < 3; ++i)
    vartheta_[i] = std::clamp(vartheta_[i], 0.0, i < 2 ? vartheta12_max_ : vartheta3_max_);
}

void MitMrac::reset() {
  reference_model_.set_omega(omega_m_);
  reference_model_.reset();
  for (auto& f : sensitivity_) {
    f.set_omega(omega_m_);
    f.reset();
  }
  vartheta_ = vartheta0_;
  initialised_ = false;
  theta_c_ = theta_m_ = theta_m_dot_ = error_ = u_tilde_ = adapting_ = 0.0;
  phi_ = {};
}

Output MitMrac::update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) {
  const double limit = command_limit_.limit(m.u);
  theta_c_ = std::clamp(ref.theta, -limit, limit);
  if (!initialised_) {
    // Start every filter at rest at the current attitude, so a vehicle that starts pitched does not
    // see a spurious model-following error.
    reference_model_.reset(m.theta);
    sensitivity_[0].reset(m.theta);
    sensitivity_[1].reset(m.theta);
    sensitivity_[2].reset(m.q);
    initialised_ = true;
  }

  theta_m_ = reference_model_.y();
  theta_m_dot_ = reference_model_.y_dot();
  error_ = m.theta - theta_m_;
  phi_ = {sensitivity_[0].y(), -sensitivity_[1].y(), -sensitivity_[2].y()};

  const bool frozen = freeze_when_saturated_ != 0.0 && fb.stern_saturated;
  adapting_ = frozen ? 0.0 : 1.0;
  if (!frozen) {
    double gain = gamma_;
    if (rule_ == MitRule::Normalised)
      gain /= alpha_ + phi_[0] * phi_[0] + phi_[1] * phi_[1] + phi_[2] * phi_[2];
    for (std::size_t i = 0; i < 3; ++i) {
      const double upper = i < 2 ? vartheta12_max_ : vartheta3_max_;
      vartheta_[i] = std::clamp(vartheta_[i] - dt * gain * phi_[i] * error_, 0.0, upper);
    }
  }

  u_tilde_ = vartheta_[0] * theta_c_ - vartheta_[1] * m.theta - vartheta_[2] * m.q;

  reference_model_.step(theta_c_, dt);
  sensitivity_[0].step(theta_c_, dt);
  sensitivity_[1].step(m.theta, dt);
  sensitivity_[2].step(m.q, dt);

  Output out;
  out.stern = -u_tilde_;
  out.theta_cmd = theta_c_;
  return out;
}

}  // namespace divesim::control
