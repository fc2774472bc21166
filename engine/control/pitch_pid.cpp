#include "control/pitch_pid.hpp"

#include <algorithm>

#include "control/speed_schedule.hpp"

namespace divesim::control {

PitchPid::PitchPid() : BasicController("pitch_pid") {
  auto& p = params();
  command_limit_.add_parameters(p);
  law_.add_parameters(p);
  auto& s = signal_table();
  s.add("theta_c", "rad", "pitch command after the limit", &theta_c_);
  s.add("e_theta", "rad", "pitch error theta - theta_c", &law_.error());
  s.add("I_theta", "rad s", "pitch-error integral", &law_.integral());
  s.add("feedforward", "rad", "hydrostatic feed-forward BG_B sin(theta_c)/(M_ds u^2)", &law_.feedforward());
  s.add("gain_scale", "-", "gain schedule (u_ref/u)^2", &law_.gain_scale());
  s.add("delta_s", "rad", "stern-plane command", &delta_s_);
  s.explain({"e_theta", "I_theta", "feedforward", "delta_s"});
  reset();
}

void PitchPid::reset() {
  law_.reset();
  theta_c_ = delta_s_ = 0.0;
}

Output PitchPid::update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) {
  const double u = std::max(m.u, kMinControlSpeed);
  const double limit = command_limit_.limit(u);
  theta_c_ = std::clamp(ref.theta, -limit, limit);
  delta_s_ = law_.update(m.theta, m.q, theta_c_, u, fb.stern_saturated, dt);
  Output out;
  out.stern = delta_s_;
  out.theta_cmd = theta_c_;
  return out;
}

}  // namespace divesim::control
