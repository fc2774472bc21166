#include "control/backstepping_adaptive.hpp"

#include <algorithm>
#include <cmath>

namespace divesim::control {
namespace {
constexpr std::array<const char*, 4> kNames{"M_uw", "M_uq", "minus_BG_B", "M_0"};
constexpr std::array<const char*, 4> kUnits{"kg", "kg m", "N m", "N m"};
}  // namespace

AdaptiveBackstepping::AdaptiveBackstepping() : Backstepping("backstepping_adaptive") {
  auto& p = params();
  // Gamma = diag(2e7, 2e7, 2e6, 2e6), i.e. Gamma/J ~ 5.9e3, 5.9e3, 590, 590. model.md §3c has 2e5 for
  // M_0; that takes > 800 s to learn a 110 N m trim moment at 1 m/s, 2e6 does it in ~90 s.
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string n = kNames[i];
    const std::string u = kUnits[i];
    p.add("gamma_" + n, "SI", "Gamma entry of the " + n + " estimate (its rate is Gamma phi q~/J)", 0.0, 1e12,
          &gamma_[i]);
    p.add(n + "_min", u, "projection box: lower bound of the " + n + " estimate", -1e7, 1e7, &lower_[i]);
    p.add(n + "_max", u, "projection box: upper bound of the " + n + " estimate", -1e7, 1e7, &upper_[i]);
  }
  p.add("M_0_initial", "N m", "initial estimate of the constant pitch moment", -1e4, 1e4, &m0_initial_);
  p.add("freeze_when_saturated", "-", "1: no adaptation while the stern plane is saturated (anti-windup)",
        0.0, 1.0, &freeze_when_saturated_, ParamKind::Flag);

  auto& s = signal_table();
  for (std::size_t i = 0; i < 4; ++i)
    s.add(std::string("hat_") + kNames[i], kUnits[i], std::string("estimate of ") + kNames[i], &estimate_[i]);
  s.add("adapting", "-", "1 while the estimates adapt, 0 while frozen", &adapting_);
  s.explain({"hat_M_uw", "hat_M_uq", "hat_minus_BG_B", "hat_M_0"});
  s.flag("adapting");
  reset();
}

void AdaptiveBackstepping::reset_adaptation() {
  // The nominal model is the initial estimate; M_0 starts at its own parameter.
  estimate_ = {model().M_uw, model().M_uq, -model().BG_B, m0_initial_};
  for (std::size_t i = 0; i < 4; ++i)
    estimate_[i] = std::clamp(estimate_[i], lower_[i], std::max(lower_[i], upper_[i]));
  adapting_ = 0.0;
}

std::array<double, 4> AdaptiveBackstepping::regressor(const Measurement& m, double u, double q_cancel) {
  return {u * m.w, u * q_cancel, std::sin(m.theta), 1.0};
}

double AdaptiveBackstepping::step3_moment(const Measurement& m, double u, double q_cancel) {
  const auto phi = regressor(m, u, q_cancel);
  double moment = model().M_qq * q_cancel * std::abs(q_cancel);
  for (std::size_t i = 0; i < 4; ++i) moment += phi[i] * estimate_[i];
  return moment;
}

void AdaptiveBackstepping::after_step3(const Measurement& m, double u, double q_cancel, double q_tilde,
                                       bool saturated, double dt) {
  const bool frozen = freeze_when_saturated_ != 0.0 && saturated;
  adapting_ = frozen ? 0.0 : 1.0;
  if (frozen) return;
  const auto phi = regressor(m, u, q_cancel);
  for (std::size_t i = 0; i < 4; ++i) {
    const double next = estimate_[i] + dt * gamma_[i] * phi[i] * q_tilde / model().J;
    estimate_[i] = std::clamp(next, lower_[i], std::max(lower_[i], upper_[i]));
  }
}

}  // namespace divesim::control
