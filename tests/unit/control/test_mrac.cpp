// The three MRAC pitch loops on the linearised INFANTE dive plane at 0.5 m/s, against the [D-sim]
// numbers of model.md §3a: MIT-rule convergence and its amplitude sensitivity, the normalised
// rule's insensitivity, Lyapunov MRAC reaching the command, the fin-limited 0.5 rad case, and
// frozen adaptation while saturated.
#include <gtest/gtest.h>

#include <cmath>

#include "control/mrac_lyapunov.hpp"
#include "control/registry.hpp"
#include "dive_plane_rig.hpp"

namespace divesim::control {
namespace {

using testing::kDeg;

struct StepResult {
  testing::Trace trace;
  double relative_error;  // |theta(T) - theta_c| / theta_c
};

StepResult pitch_step(const std::string& name, double step_deg, double duration,
                      const std::map<std::string, double>& params = {}) {
  auto c = create_controller(name, params);
  testing::DivePlaneRig rig(testing::infante("B"), 0.5);
  Reference ref;
  ref.theta = step_deg * kDeg;
  StepResult r{testing::run_closed_loop(
                   *c, rig, [&](double) { return ref; }, duration),
               0.0};
  r.relative_error = std::abs(r.trace.theta.back() - ref.theta) / std::abs(ref.theta);
  return r;
}

TEST(MitMrac, ConvergesOnTheLinearDivePlane) {
  // [D-sim], gamma = 300: 5 % after 50 s for a 2 deg step.
  const auto r = pitch_step("mrac_mit", 2.0, 50.0, {{"gamma", 300}});
  EXPECT_LT(r.relative_error, 0.08);
  // The adaptive gains moved away from vartheta0 = [1, 1, 2].
  auto c = create_controller("mrac_mit", {{"gamma", 300}});
  testing::DivePlaneRig rig(testing::infante("B"), 0.5);
  Reference ref;
  ref.theta = 2.0 * kDeg;
  const auto tr = testing::run_closed_loop(
      *c, rig, [&](double) { return ref; }, 50.0);
  const auto v1 = testing::signal_index(*c, "vartheta1");
  EXPECT_GT(tr.signals.back()[v1], 1.5);
}

TEST(MitMrac, AdaptationSpeedDependsOnTheCommandAmplitude) {
  // [D-sim], gamma = 1000: 8 % (1 deg), 11 % (2 deg), 87 % (5 deg) after 50 s: the thesis'
  // "very sensitive to the reference signal's amplitude".
  const double e1 = pitch_step("mrac_mit", 1.0, 50.0, {{"gamma", 1000}}).relative_error;
  const double e2 = pitch_step("mrac_mit", 2.0, 50.0, {{"gamma", 1000}}).relative_error;
  const double e5 = pitch_step("mrac_mit", 5.0, 50.0, {{"gamma", 1000}}).relative_error;
  EXPECT_LT(e1, 0.12);
  EXPECT_LT(e2, 0.15);
  EXPECT_GT(e5, 0.5);
}

TEST(NormalisedMrac, IsInsensitiveToTheStepSize) {
  // [D-sim]: 2 and 5 deg steps both within 2.5 % after 50 s.
  EXPECT_LT(pitch_step("mrac_normalised", 2.0, 50.0).relative_error, 0.025);
  EXPECT_LT(pitch_step("mrac_normalised", 5.0, 50.0).relative_error, 0.025);
  EXPECT_LT(pitch_step("mrac_normalised", -3.0, 50.0).relative_error, 0.025);
}

TEST(LyapunovMrac, ReachesTheCommandedPitch) {
  // [D-sim]: 2.00 and 5.00 deg by 100 s, from k(0) = 0.
  EXPECT_LT(pitch_step("mrac_lyapunov", 2.0, 100.0).relative_error, 0.005);
  EXPECT_LT(pitch_step("mrac_lyapunov", 5.0, 100.0).relative_error, 0.005);
}

TEST(LyapunovMrac, SolvesPForTheReferenceModel) {
  LyapunovMrac c;
  EXPECT_NEAR(c.lyapunov_matrix()(0, 1), 12.5, 1e-9);  // omega_m = 0.2 (see test_tables_filters)
  c.set("omega_m", 0.5);
  // A_m = [[0, 1], [-0.25, -1]]: p12 = 1/(2 w^2) = 2, p22 = (1 + 2 p12)/(4 w) = 2.5.
  EXPECT_NEAR(c.lyapunov_matrix()(0, 1), 2.0, 1e-9);
  EXPECT_NEAR(c.lyapunov_matrix()(1, 1), 2.5, 1e-9);
}

TEST(Mrac, HalfARadianIsFinLimitedNearNineDegrees) {
  // model.md §3a "Feasibility": for a 0.5 rad command all schemes saturate at theta = 8.6 deg.
  const std::map<std::string, double> no_limit{{"schedule_theta_max", 0}, {"theta_max_deg", 90}};
  for (const char* name : {"mrac_mit", "mrac_normalised", "mrac_lyapunov"}) {
    const auto r = pitch_step(name, 0.5 / kDeg, 150.0, no_limit);
    EXPECT_NEAR(r.trace.theta.back() / kDeg, 8.6, 0.25) << name;
    EXPECT_NEAR(std::abs(r.trace.stern.back()) / kDeg, 25.0, 1e-6) << name;
  }
}

TEST(Mrac, AdaptationIsFrozenWhileTheSternPlaneIsSaturated) {
  const std::map<std::string, double> no_limit{{"schedule_theta_max", 0}, {"theta_max_deg", 90}};
  for (const char* name : {"mrac_mit", "mrac_normalised", "mrac_lyapunov"}) {
    auto c = create_controller(name, no_limit);
    testing::DivePlaneRig rig(testing::infante("B"), 0.5);
    Reference ref;
    ref.theta = 0.5;
    const auto tr = testing::run_closed_loop(
        *c, rig, [&](double) { return ref; }, 100.0);
    const bool lyapunov = std::string(name) == "mrac_lyapunov";
    const auto g = testing::signal_index(*c, lyapunov ? "k_r" : "vartheta1");
    const auto adapting = testing::signal_index(*c, "adapting");
    std::size_t frozen_ticks = 0;
    for (std::size_t k = 1; k < tr.t.size(); ++k) {
      if (tr.signals[k][adapting] == 0.0) {
        ++frozen_ticks;
        EXPECT_EQ(tr.signals[k][g], tr.signals[k - 1][g]) << name << " at t = " << tr.t[k];
      }
    }
    EXPECT_GT(frozen_ticks, tr.t.size() / 2) << name;  // the fin is saturated most of the run
    // Without the freeze the same run winds the gain up much further.
    auto free_running = create_controller(
        name, {{"schedule_theta_max", 0}, {"theta_max_deg", 90}, {"freeze_when_saturated", 0}});
    testing::DivePlaneRig rig2(testing::infante("B"), 0.5);
    const auto tr2 = testing::run_closed_loop(
        *free_running, rig2, [&](double) { return ref; }, 100.0);
    EXPECT_GT(std::abs(tr2.signals.back()[g]), 1.5 * std::abs(tr.signals.back()[g])) << name;
  }
}

TEST(MitMrac, ReferenceModelIsCriticallyDampedAtOmegaM) {
  auto c = create_controller("mrac_normalised");
  testing::DivePlaneRig rig(testing::infante("B"), 0.5);
  Reference ref;
  ref.theta = 3.0 * kDeg;
  const auto tr = testing::run_closed_loop(
      *c, rig, [&](double) { return ref; }, 40.0);
  const auto im = testing::signal_index(*c, "theta_m");
  for (std::size_t k = 0; k < tr.t.size(); k += 100) {
    // theta_m at tick k has seen the command for k ticks.
    const double t = tr.t[k];
    EXPECT_NEAR(tr.signals[k][im], ref.theta * (1.0 - std::exp(-0.2 * t) * (1.0 + 0.2 * t)), 1e-12);
  }
}

}  // namespace
}  // namespace divesim::control
