// Command-filtered Lyapunov backstepping depth controller (model.md §3c, the corrected form of the
// thesis' ch. 4; Krstic, Kanellakopoulos & Kokotovic 1995; Farrell, Polycarpou, Sharma & Dong 2009).
// A depth controller that computes delta_s directly.
//
// With z~ = z - z_r, R = sqrt(U^2 + w^2), phi_w = atan2(w, U) (so dz/dt = R sin(phi_w - theta)):
//   step 1  theta_d = sat(phi_w - asin(sat((dz_r/dt - k_z z~)/R, ±sin theta_max)), ±theta_max),
//           command-filtered (omega_f, zeta = 1) to theta_f, dtheta_f/dt
//   step 2  theta~ = theta - theta_f,  q_d = dtheta_f/dt - k_theta theta~ + (R c/lambda) z~,
//           c = cos(phi_w - (theta + theta_f)/2) (cancels the z~-theta~ cross term of V);
//           filtered to q_f, dq_f/dt
//   step 3  q~ = q - q_f,
//           delta_s = [J (dq_f/dt - k_q q~ - theta~) - M_hat(u, w, q*, theta)] / (M_ds u^2)
//           with M_hat the controller's pitch model (virtual step3_moment(); M_wdot w_dot is
//           treated as a disturbance) and q* = q_f (default, keep_natural_damping = 1) or q.
//   V = z~^2/(2 lambda) + theta~^2/2 + q~^2/2 gives dV/dt = -k_z z~^2/lambda - k_theta theta~^2
//   - k_q q~^2 away from saturation and filter error; heave is stable internal dynamics.
//
// Two deviations from model.md §3c, both found on the linearised INFANTE plant (see
// tests/unit/control/test_backstepping.cpp) and both keeping the Lyapunov argument:
//   * keep_natural_damping: model.md cancels the whole pitch damping M_uq u q + M_qq q|q| and
//     imposes k_q = 0.8 instead, which is *less* than the bare vehicle's |M_uq| u / J (1.9 s^-1 at
//     0.5 m/s, 5.6 s^-1 at 1.5 m/s); with the 10 deg/s stern rate limit that turns into a
//     +-0.3 m limit cycle at >= 1.5 m/s under Set A/Set B mismatch. Cancelling only the damping
//     of the filtered rate q_f leaves M_uq u q~ + M_qq (q|q| - q_f|q_f|) acting on q~; both are
//     dissipative, so dV/dt only gains a negative term (Krstic et al.: do not cancel useful
//     nonlinearities).
//   * heave_filter_omega: phi_w = atan2(w, U) fed back with the measured w closes a fast positive
//     loop through the fin's own heave force Z_ds u^2 delta_s (theta_d up -> delta_s down -> w up
//     -> theta_d up), a +-0.05 m, +-25 deg fin limit cycle at 0.5 m/s. phi_w only has to
//     compensate the slow heave (e.g. from W - B), so w is low-passed first.
// Do not use k_z = 1.61 (the thesis' C1): it limit-cycles (registered as "backstepping_thesis" to
// show exactly that).
#pragma once

#include "control/basic_controller.hpp"
#include "control/pitch_command_limit.hpp"
#include "control/pitch_model.hpp"
#include "control/second_order_filter.hpp"

namespace divesim::control {

struct BacksteppingGains {
  double k_z = 0.05;      // [1/s]
  double k_theta = 0.4;   // [1/s]
  double k_q = 0.8;       // [1/s]
  double lambda = 100.0;  // [m^2/rad^2] weight of z~ in V
  double omega_f = 2.0;   // command-filter bandwidth [rad/s]
};

class Backstepping : public BasicController {
 public:
  // name: registry name; gains: the defaults of this variant.
  explicit Backstepping(std::string name = "backstepping", const BacksteppingGains& gains = {});

  void reset() override;
  Output update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb, double dt) override;

  double lyapunov() const { return v_; }

 protected:
  // The pitch moment the fin must overcome, J q_dot - M_ds u^2 delta_s, as the controller models it.
  // The adaptive variant replaces it with its estimate and adapts on q~ afterwards.
  // q_cancel is the pitch rate whose damping the law cancels (q_f or q, see keep_natural_damping).
  virtual double step3_moment(const Measurement& m, double u, double q_cancel) {
    return model_.unforced_moment(u, m.w, q_cancel, m.theta);
  }
  // Called after the stern command is formed, with the current q~ and whether the fin saturated.
  virtual void after_step3(const Measurement&, double /*u*/, double /*q_cancel*/, double /*q_tilde*/,
                           bool /*saturated*/, double /*dt*/) {}
  virtual void reset_adaptation() {}

  const NominalPitchModel& model() const { return model_; }

 private:
  void parameters_changed() override;

  BacksteppingGains gains_;
  NominalPitchModel model_;
  PitchCommandLimit command_limit_;
  double prefilter_omega_ = 0.0;  // [rad/s]; 0 = use the reference as given

  double heave_omega_ = 0.1;           // [rad/s]
  double keep_natural_damping_ = 1.0;  // flag
  CriticallyDampedFilter prefilter_, theta_filter_, q_filter_, heave_filter_;
  bool initialised_ = false;

  // Signals.
  double z_r_ = 0, z_r_dot_ = 0, z_tilde_ = 0, theta_d_ = 0, theta_f_ = 0, theta_f_dot_ = 0;
  double theta_tilde_ = 0, q_d_ = 0, q_f_ = 0, q_f_dot_ = 0, q_tilde_ = 0, v_ = 0, v_dot_nominal_ = 0;
  double delta_s_ = 0;
};

}  // namespace divesim::control
