// The cascade PID autopilot of model.md §3d on the linearised dive plane: the [D-sim] step
// responses, anti-windup of both integrators, and the speed schedule of the inner gains.
#include <gtest/gtest.h>

#include "control/registry.hpp"
#include "step_metrics.hpp"

namespace divesim::control {
namespace {

using testing::depth_run;
using testing::depth_step;
using testing::kDeg;

TEST(PidDepth, TenMetreStepMatchesTheDesignNumbers) {
  // [D-sim]: t90 = 198 s, within 5 % by 213 s, 3.8 % overshoot at 0.5 m/s; t90 = 85 s at 1 m/s.
  auto c = create_controller("pid");
  const auto s = depth_step(depth_run(*c, testing::infante("B"), 0.5, 10.0, 900.0), 10.0);
  EXPECT_NEAR(s.t90, 198.0, 15.0);
  EXPECT_LT(s.settle5, 240.0);
  EXPECT_LT(s.overshoot, 0.05);
  EXPECT_NEAR(s.final_depth, 10.0, 0.02);
  auto fast = create_controller("pid");
  EXPECT_NEAR(depth_step(depth_run(*fast, testing::infante("B"), 1.0, 10.0, 300.0), 10.0).t90, 85.0, 10.0);
}

TEST(PidDepth, IntegralActionRemovesTheBuoyancyOffset) {
  // W - B = 22.4 N: the fuzzy loops keep a +0.2 m offset (model.md §3b); the PI depth loop not.
  auto c = create_controller("pid");
  const auto s = depth_step(depth_run(*c, testing::infante("B", 22.4), 0.5, 10.0, 1500.0), 10.0);
  EXPECT_NEAR(s.final_depth, 10.0, 0.01);
}

TEST(PidDepth, IntegratorsDoNotWindUpWhileSaturated) {
  // A 60 m step saturates theta_d for minutes; the depth integral must not grow then, and the
  // pitch integral must not grow while the stern plane is saturated.
  auto c = create_controller("pid", {{"prefilter_omega", 0}});
  testing::DivePlaneRig rig(testing::infante("B"), 0.5);
  Reference ref;
  ref.z = 60.0;
  const auto tr = testing::run_closed_loop(
      *c, rig, [&](double) { return ref; }, 300.0);
  const auto iz = testing::signal_index(*c, "I_z"), ith = testing::signal_index(*c, "I_theta");
  const auto outer = testing::signal_index(*c, "outer_saturated");
  std::size_t outer_saturated = 0, fin_saturated = 0;
  for (std::size_t k = 1; k < tr.t.size(); ++k) {
    if (tr.signals[k][outer] == 1.0) {
      ++outer_saturated;
      EXPECT_EQ(tr.signals[k][iz], tr.signals[k - 1][iz]) << tr.t[k];
    }
    if (tr.saturated[k - 1]) {  // the feedback the controller saw at tick k
      ++fin_saturated;
      EXPECT_EQ(tr.signals[k][ith], tr.signals[k - 1][ith]) << tr.t[k];
    }
  }
  EXPECT_GT(outer_saturated, tr.t.size() * 9 / 10);
  EXPECT_GT(fin_saturated, 100u);
  EXPECT_EQ(tr.signals.back()[iz], 0.0);  // it never integrated the 60 m error
}

TEST(PitchPid, GainsAreScheduledWithSpeedAndFeedForwardHoldsThePitch) {
  auto c = create_controller("pitch_pid");
  Measurement m;
  m.u = 1.0;
  Reference ref;
  ref.theta = -5.0 * kDeg;
  (void)c->update(m, ref, {}, 0.02);
  std::vector<double> v(c->signals().size());
  c->signal_values(v);
  EXPECT_DOUBLE_EQ(v[testing::signal_index(*c, "gain_scale")], 0.25);  // (0.5 / 1.0)^2
  // Feed-forward: the fin moment that balances the restoring moment at theta_c.
  EXPECT_NEAR(v[testing::signal_index(*c, "feedforward")], 897.8 * std::sin(-5.0 * kDeg) / (-791.3 * 1.0),
              1e-12);
  // On the plant, the pitch loop settles on the command without steady error.
  auto loop = create_controller("pitch_pid");
  testing::DivePlaneRig rig(testing::infante("B"), 0.5);
  ref.theta = 4.0 * kDeg;
  const auto tr = testing::run_closed_loop(
      *loop, rig, [&](double) { return ref; }, 120.0);
  EXPECT_NEAR(tr.theta.back() / kDeg, 4.0, 0.02);
}

}  // namespace
}  // namespace divesim::control
