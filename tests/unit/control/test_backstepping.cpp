// Backstepping on the linearised INFANTE dive plane: the 3 m step of the thesis' ch. 4 within the
// physically possible time, the Lyapunov function decreasing away from saturation, the thesis'
// C1 = 1.61 limit cycle, the two documented deviations from model.md §3c, and adaptive
// backstepping removing the depth offset of an unmodelled trim moment.
#include <gtest/gtest.h>

#include <cmath>

#include "control/backstepping_adaptive.hpp"
#include "control/registry.hpp"
#include "step_metrics.hpp"

namespace divesim::control {
namespace {

using testing::depth_run;
using testing::depth_step;

TEST(Backstepping, ThreeMetreStepAtHalfAMetrePerSecond) {
  // model.md §4: 3 m needs >= 60 s at 0.05 m/s of dive rate; expect t90 of 65-90 s, no limit cycle.
  auto c = create_controller("backstepping");
  const auto s = depth_step(depth_run(*c, testing::infante("B"), 0.5, 3.0, 400.0), 3.0);
  EXPECT_GE(s.t90, 55.0);
  EXPECT_LE(s.t90, 100.0);
  EXPECT_LT(s.settle5, 100.0);
  EXPECT_LT(s.overshoot, 0.05);
  EXPECT_LT(s.late_peak_to_peak, 0.002);
  EXPECT_NEAR(s.final_depth, 3.0, 0.002);
}

TEST(Backstepping, FasterWithSpeedAndNoOffsetOrLimitCycleUnderSetAPlantMismatch) {
  // model.md [D-sim] (Set B plant): t90 = 52, 37, 31 s at 1.0, 1.5, 2.0 m/s for 10 m. Keeping the
  // vehicle's own pitch damping makes this implementation faster still.
  const double model_md_t90[] = {52.0, 37.0, 31.0};
  const double speeds[] = {1.0, 1.5, 2.0};
  for (int i = 0; i < 3; ++i) {
    for (const char* set : {"B", "A"}) {
      auto c = create_controller("backstepping");
      const auto s = depth_step(depth_run(*c, testing::infante(set, 22.4), speeds[i], 10.0, 300.0), 10.0);
      EXPECT_LT(s.t90, model_md_t90[i]) << set << " " << speeds[i];
      EXPECT_LT(s.overshoot, 0.02) << set << " " << speeds[i];
      EXPECT_NEAR(s.final_depth, 10.0, 0.01) << set << " " << speeds[i];
      EXPECT_LT(s.late_peak_to_peak, 0.01) << set << " " << speeds[i];
    }
  }
}

TEST(Backstepping, LyapunovFunctionDecreasesAwayFromSaturation) {
  // A 0.3 m correction at 0.5 m/s keeps theta_d inside its limit; sampled once a second, V falls
  // monotonically while the stern plane is free, and by three orders of magnitude in 50 s.
  auto c = create_controller("backstepping");
  testing::DivePlaneRig rig(testing::infante("B"), 0.5);
  Reference ref;
  ref.z = 0.3;
  const auto tr = testing::run_closed_loop(
      *c, rig, [&](double) { return ref; }, 60.0);
  const auto iv = testing::signal_index(*c, "V");
  double previous = tr.signals[0][iv];
  std::size_t checked = 0;
  for (std::size_t k = 400; k <= 2500; k += 50) {  // 8 s ... 50 s (the first seconds move the fin)
    EXPECT_FALSE(tr.saturated[k]) << tr.t[k];
    if (k > 400) {
      EXPECT_LT(tr.signals[k][iv], previous) << "V rose at t = " << tr.t[k];
      ++checked;
    }
    previous = tr.signals[k][iv];
  }
  EXPECT_GT(checked, 40u);
  EXPECT_LT(tr.signals[2500][iv], 1e-3 * tr.signals[0][iv]);
}

TEST(Backstepping, ThesisGainLimitCycles) {
  // model.md §3c: with k_z = C1 = 1.61 the depth loop limit-cycles about +-0.3 m around 3 m.
  auto c = create_controller("backstepping_thesis");
  EXPECT_EQ(c->get("k_z"), 1.61);
  const auto s = depth_step(depth_run(*c, testing::infante("B"), 0.5, 3.0, 800.0), 3.0);
  EXPECT_GT(s.late_peak_to_peak, 0.4);
  EXPECT_LT(s.late_peak_to_peak, 1.0);
}

TEST(Backstepping, ModelMdLiteralFormLimitCyclesWhichIsWhyItIsNotTheDefault) {
  // Regression for the two deviations documented in backstepping.hpp: with the measured w in
  // phi_w and the full damping cancelled, the corrected gains cycle +-5 cm at 0.5 m/s with the
  // stern plane banging between its stops, and +-0.3 m at 1.5 m/s with a Set A plant.
  auto literal = create_controller("backstepping", {{"heave_filter_omega", 0}, {"keep_natural_damping", 0}});
  const auto slow = depth_step(depth_run(*literal, testing::infante("B"), 0.5, 3.0, 800.0), 3.0);
  EXPECT_GT(slow.late_peak_to_peak, 0.05);
  auto literal_fast =
      create_controller("backstepping", {{"heave_filter_omega", 0}, {"keep_natural_damping", 0}});
  const auto fast = depth_step(depth_run(*literal_fast, testing::infante("A", 22.4), 1.5, 10.0, 600.0), 10.0);
  EXPECT_GT(fast.late_peak_to_peak, 0.3);
}

TEST(AdaptiveBackstepping, RemovesTheOffsetOfAnUnmodelledTrimMoment) {
  // Plant: Set A, W - B = 22.4 N and the CG 5 mm forward of the CB (a -110 N m nose-down trim
  // moment); controller: the nominal Set B model, which knows none of it. At 1 m/s the fixed
  // model leaves a steady depth error; the adaptive law learns M_0 and removes it.
  auto plant = testing::infante("A", 22.4);
  plant.r_G.x() = 0.005;
  const double trim_moment = -plant.r_G.x() * plant.weight();

  auto fixed = create_controller("backstepping");
  const auto f = depth_step(depth_run(*fixed, plant, 1.0, 10.0, 600.0), 10.0);
  EXPECT_GT(std::abs(f.final_depth - 10.0), 0.1);

  AdaptiveBackstepping adaptive;
  const auto a = depth_step(depth_run(adaptive, plant, 1.0, 10.0, 600.0), 10.0);
  EXPECT_LT(std::abs(a.final_depth - 10.0), 0.005);
  EXPECT_LT(a.settle5, 60.0);
  // M_0 absorbs every constant moment error; here that is the trim moment.
  EXPECT_NEAR(adaptive.estimate()[3], trim_moment, 0.1 * std::abs(trim_moment));
  // Every estimate stays in its projection box.
  for (std::size_t i = 0; i < 4; ++i) {
    static const char* names[] = {"M_uw", "M_uq", "minus_BG_B", "M_0"};
    EXPECT_GE(adaptive.estimate()[i], adaptive.get(std::string(names[i]) + "_min"));
    EXPECT_LE(adaptive.estimate()[i], adaptive.get(std::string(names[i]) + "_max"));
  }
}

TEST(AdaptiveBackstepping, StartsFromTheNominalModelAndExportsItsEstimates) {
  auto c = create_controller("backstepping_adaptive", {{"M_uw", 3000.0}, {"M_0_initial", 12.0}});
  std::vector<double> v(c->signals().size());
  c->signal_values(v);
  EXPECT_EQ(v[testing::signal_index(*c, "hat_M_uw")], 3000.0);
  EXPECT_EQ(v[testing::signal_index(*c, "hat_minus_BG_B")], -897.8);
  EXPECT_EQ(v[testing::signal_index(*c, "hat_M_0")], 12.0);
}

}  // namespace
}  // namespace divesim::control
