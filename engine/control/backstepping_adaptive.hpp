// Adaptive backstepping (model.md §3c, "adaptive variant"): the structure of Backstepping, with the
// pitch model of step 3 written linear in its unknowns,
//   J q_dot = phi' vartheta + M_qq q|q| + M_ds u^2 delta_s,  phi = [u w, u q*, sin(theta), 1],
//   vartheta = [M_uw, M_uq, -BG_B, M_0]   (M_0: any constant pitch moment, e.g. from W - B),
// the estimate vartheta_hat used in step 3 and updated by vartheta_hat_dot = Gamma phi q~ / J. This
// adds vartheta~' Gamma^-1 vartheta~ / 2 to V and keeps dV/dt as for the known model. Each estimate
// is projected onto its box and the update is frozen while the actuator is saturated. The fin
// effectiveness M_ds u^2 is taken as known (its sign certainly is). With keep_natural_damping
// (q* = q_f) the remainder M_uq u q~ is dissipative as long as the true M_uq < 0, which the
// projection box M_uq_max < 0 encodes.
#pragma once

#include <array>

#include "control/backstepping.hpp"

namespace divesim::control {

class AdaptiveBackstepping final : public Backstepping {
 public:
  AdaptiveBackstepping();

  const std::array<double, 4>& estimate() const { return estimate_; }

 private:
  double step3_moment(const Measurement& m, double u, double q_cancel) override;
  void after_step3(const Measurement& m, double u, double q_cancel, double q_tilde, bool saturated,
                   double dt) override;
  void reset_adaptation() override;
  static std::array<double, 4> regressor(const Measurement& m, double u, double q_cancel);

  std::array<double, 4> gamma_{2e7, 2e7, 2e6, 2e6};
  std::array<double, 4> lower_{-2e4, -5e4, -3000.0, -500.0};
  std::array<double, 4> upper_{2e4, -1e3, 0.0, 500.0};
  double m0_initial_ = 0.0;
  double freeze_when_saturated_ = 1.0;

  std::array<double, 4> estimate_{};
  double adapting_ = 0;
};

}  // namespace divesim::control
