#include "control/backstepping.hpp"

#include <algorithm>
#include <cmath>

#include "control/speed_schedule.hpp"

namespace divesim::control {

Backstepping::Backstepping(std::string name, const BacksteppingGains& gains)
    : BasicController(std::move(name)), gains_(gains) {
  auto& p = params();
  p.add("k_z", "1/s", "depth-error gain of step 1 (0.05; the thesis' C1 = 1.61 limit-cycles)", 0.0, 10.0,
        &gains_.k_z);
  p.add("k_theta", "1/s", "pitch-error gain of step 2", 0.0, 20.0, &gains_.k_theta);
  p.add("k_q", "1/s", "pitch-rate-error gain of step 3", 0.0, 50.0, &gains_.k_q);
  p.add("lambda", "m^2/rad^2", "weight of the depth error in V = z~^2/(2 lambda) + ...", 1e-3, 1e6,
        &gains_.lambda);
  p.add("omega_f", "rad/s", "bandwidth of the theta_d and q_d command filters", 0.01, 50.0, &gains_.omega_f);
  p.add("heave_filter_omega", "rad/s", "low-pass on w before it enters phi_w; 0 uses w as measured", 0.0,
        10.0, &heave_omega_);
  p.add("keep_natural_damping", "-",
        "1: cancel only the damping of q_f, the vehicle damps q~ itself; 0: cancel all", 0.0, 1.0,
        &keep_natural_damping_, ParamKind::Flag);
  p.add("prefilter_omega", "rad/s", "depth-reference prefilter bandwidth; 0 uses the reference as given", 0.0,
        10.0, &prefilter_omega_);
  command_limit_.add_parameters(p);
  model_.add_parameters(p);

  auto& s = signal_table();
  s.add("z_r", "m", "depth reference after the prefilter", &z_r_);
  s.add("z_r_dot", "m/s", "depth-reference rate after the prefilter", &z_r_dot_);
  s.add("z_tilde", "m", "depth error z - z_r", &z_tilde_);
  s.add("theta_d", "rad", "virtual control of step 1 (pitch)", &theta_d_);
  s.add("theta_f", "rad", "command-filtered theta_d", &theta_f_);
  s.add("theta_f_dot", "rad/s", "its rate", &theta_f_dot_);
  s.add("theta_tilde", "rad", "pitch error theta - theta_f", &theta_tilde_);
  s.add("q_d", "rad/s", "virtual control of step 2 (pitch rate)", &q_d_);
  s.add("q_f", "rad/s", "command-filtered q_d", &q_f_);
  s.add("q_f_dot", "rad/s^2", "its rate", &q_f_dot_);
  s.add("q_tilde", "rad/s", "pitch-rate error q - q_f", &q_tilde_);
  s.add("V", "-", "Lyapunov function z~^2/(2 lambda) + theta~^2/2 + q~^2/2", &v_);
  s.add("V_dot_nominal", "1/s", "its nominal rate -k_z z~^2/lambda - k_theta theta~^2 - k_q q~^2",
        &v_dot_nominal_);
  s.add("delta_s", "rad", "stern-plane command", &delta_s_);
  // The depth error, the virtual pitch command it asks for, the pitch error, and V falling.
  s.explain({"z_tilde", "theta_d", "theta_tilde", "V"});
  parameters_changed();
  reset();
}

void Backstepping::parameters_changed() {
  prefilter_.set_omega(prefilter_omega_ > 0.0 ? prefilter_omega_ : 1.0);
  theta_filter_.set_omega(gains_.omega_f);
  q_filter_.set_omega(gains_.omega_f);
  heave_filter_.set_omega(heave_omega_ > 0.0 ? heave_omega_ : 1.0);
}

void Backstepping::reset() {
  initialised_ = false;
  z_r_ = z_r_dot_ = z_tilde_ = theta_d_ = theta_f_ = theta_f_dot_ = 0.0;
  theta_tilde_ = q_d_ = q_f_ = q_f_dot_ = q_tilde_ = v_ = v_dot_nominal_ = delta_s_ = 0.0;
  reset_adaptation();
}

Output Backstepping::update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb,
                            double dt) {
  if (!initialised_) {
    // Filters start at rest at the vehicle's current state: no artificial initial errors.
    prefilter_.reset(m.z);
    theta_filter_.reset(m.theta);
    q_filter_.reset(m.q);
    heave_filter_.reset(m.w);
    initialised_ = true;
  }
  const double u = std::max(m.u, kMinControlSpeed);
  const double theta_max = command_limit_.limit(u);

  if (prefilter_omega_ > 0.0) {
    z_r_ = prefilter_.y();
    z_r_dot_ = prefilter_.y_dot();
    prefilter_.step(ref.z, dt);
  } else {
    z_r_ = ref.z;
    z_r_dot_ = ref.z_dot;
  }

  // Step 1: depth -> pitch through the exact kinematics dz/dt = R sin(phi_w - theta).
  z_tilde_ = m.z - z_r_;
  const double speed = std::hypot(u, m.w);
  const double w_slow = heave_omega_ > 0.0 ? heave_filter_.y() : m.w;
  heave_filter_.step(m.w, dt);
  const double phi_w = std::atan2(w_slow, u);
  const double sin_limit = std::sin(theta_max);
  const double climb = std::clamp((z_r_dot_ - gains_.k_z * z_tilde_) / speed, -sin_limit, sin_limit);
  theta_d_ = std::clamp(phi_w - std::asin(climb), -theta_max, theta_max);
  theta_f_ = theta_filter_.y();
  theta_f_dot_ = theta_filter_.y_dot();
  theta_filter_.step(theta_d_, dt);

  // Step 2: pitch -> pitch rate; the last term cancels the z~-theta~ cross term of V.
  theta_tilde_ = m.theta - theta_f_;
  const double c = std::cos(phi_w - 0.5 * (m.theta + theta_f_));
  q_d_ = theta_f_dot_ - gains_.k_theta * theta_tilde_ + speed * c / gains_.lambda * z_tilde_;
  q_f_ = q_filter_.y();
  q_f_dot_ = q_filter_.y_dot();
  q_filter_.step(q_d_, dt);

  // Step 3: pitch rate -> stern plane by inverting the pitch model.
  q_tilde_ = m.q - q_f_;
  const double desired_moment = model_.J * (q_f_dot_ - gains_.k_q * q_tilde_ - theta_tilde_);
  const double q_cancel = keep_natural_damping_ != 0.0 ? q_f_ : m.q;
  delta_s_ = (desired_moment - step3_moment(m, u, q_cancel)) / model_.fin_moment_per_rad(u);
  after_step3(m, u, q_cancel, q_tilde_, fb.stern_saturated, dt);

  v_ = z_tilde_ * z_tilde_ / (2.0 * gains_.lambda) + 0.5 * theta_tilde_ * theta_tilde_ +
       0.5 * q_tilde_ * q_tilde_;
  v_dot_nominal_ = -gains_.k_z * z_tilde_ * z_tilde_ / gains_.lambda -
                   gains_.k_theta * theta_tilde_ * theta_tilde_ - gains_.k_q * q_tilde_ * q_tilde_;

  Output out;
  out.stern = delta_s_;
  out.theta_cmd = theta_f_;
  return out;
}

}  // namespace divesim::control
