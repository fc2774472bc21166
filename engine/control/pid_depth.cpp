#include "control/pid_depth.hpp"

#include <algorithm>
#include <cmath>

#include "control/speed_schedule.hpp"

namespace divesim::control {

PidDepth::PidDepth() : BasicController("pid") {
  auto& p = params();
  p.add("prefilter_omega", "rad/s", "depth-reference prefilter bandwidth; 0 uses the reference as given", 0.0,
        10.0, &prefilter_omega_);
  p.add("K_pz", "rad/m", "depth proportional gain at <= 0.5 m/s", 0.0, 10.0, &K_pz_);
  p.add("K_pz_fast", "rad/m", "depth proportional gain at >= 1 m/s (linear in between)", 0.0, 10.0,
        &K_pz_fast_);
  p.add("K_iz", "rad/(m s)", "depth integral gain", 0.0, 1.0, &K_iz_);
  command_limit_.add_parameters(p);
  inner_.add_parameters(p);

  auto& s = signal_table();
  s.add("z_f", "m", "prefiltered depth reference", &z_f_);
  s.add("e_z", "m", "depth error z_f - z", &e_z_);
  s.add("I_z", "m s", "depth-error integral", &depth_integral_);
  s.add("theta_d", "rad", "pitch command of the outer loop", &theta_d_);
  s.add("outer_saturated", "-", "1 while theta_d is at its limit", &outer_saturated_);
  s.add("e_theta", "rad", "pitch error theta - theta_d", &inner_.error());
  s.add("I_theta", "rad s", "pitch-error integral", &inner_.integral());
  s.add("feedforward", "rad", "hydrostatic feed-forward BG_B sin(theta_d)/(M_ds u^2)", &inner_.feedforward());
  s.add("gain_scale", "-", "inner-loop gain schedule (u_ref/u)^2", &inner_.gain_scale());
  s.add("delta_s", "rad", "stern-plane command", &delta_s_);
  // Its terms: the depth error and integral behind theta_d, the pitch error and integral behind delta_s.
  s.explain({"e_z", "I_z", "theta_d", "e_theta", "I_theta", "feedforward", "delta_s"});
  s.flag("outer_saturated");
  parameters_changed();
  reset();
}

void PidDepth::parameters_changed() {
  prefilter_.set_omega(prefilter_omega_ > 0.0 ? prefilter_omega_ : 1.0);
}

void PidDepth::reset() {
  initialised_ = false;
  depth_integral_ = 0.0;
  inner_.reset();
  z_f_ = e_z_ = theta_d_ = outer_saturated_ = delta_s_ = 0.0;
}

Output PidDepth::update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) {
  if (!initialised_) {
    prefilter_.reset(m.z);
    initialised_ = true;
  }
  const double u = std::max(m.u, kMinControlSpeed);
  if (prefilter_omega_ > 0.0) {
    z_f_ = prefilter_.y();
    prefilter_.step(ref.z, dt);
  } else {
    z_f_ = ref.z;
  }
  e_z_ = z_f_ - m.z;

  const double blend = std::clamp((u - 0.5) / 0.5, 0.0, 1.0);
  const double k_pz = K_pz_ + blend * (K_pz_fast_ - K_pz_);
  const double theta_max = command_limit_.limit(u);
  const double demand = k_pz * e_z_ + K_iz_ * depth_integral_;  // theta_d = -demand
  const bool saturated_high = demand >= theta_max, saturated_low = demand <= -theta_max;
  outer_saturated_ = saturated_high || saturated_low ? 1.0 : 0.0;
  theta_d_ = -std::clamp(demand, -theta_max, theta_max);
  // Conditional integration: never wind further into a saturated pitch command, never while the
  // stern plane is saturated.
  const bool winds_up = (saturated_high && e_z_ > 0.0) || (saturated_low && e_z_ < 0.0);
  if (!winds_up && !fb.stern_saturated) depth_integral_ += e_z_ * dt;

  delta_s_ = inner_.update(m.theta, m.q, theta_d_, u, fb.stern_saturated, dt);
  Output out;
  out.stern = delta_s_;
  out.theta_cmd = theta_d_;
  return out;
}

}  // namespace divesim::control
