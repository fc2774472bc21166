// Open-loop behaviour through each plant, against the signs and numbers of docs/model.md: positive
// stern plane dives, positive rudder turns to port, 100 N settles at sqrt(100/35.4) m/s (§2.3), and a
// neutral vehicle with zero fins holds its depth.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "physics/plant_factory.hpp"
#include "plant_runs.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing {
namespace {

constexpr double kDt = 0.005;     // 200 Hz, the simulation's physics rate
constexpr double kHold05 = 8.85;  // N: thrust that holds 0.5 m/s against X_uu = -35.4 (§2.3)

model::RigidState cruising(double u, double depth) {
  model::RigidState s;
  s.eta(2) = depth;
  s.nu(0) = u;
  return s;
}

class OpenLoop : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Plant> plant_ = make_plant(GetParam(), divesim::testing::infante(), PlantOptions{});

  model::RigidState after(const model::RigidState& s0, const model::ActuatorState& act, double duration) {
    return run(
               *plant_, s0, [act](double) { return act; }, kDt, duration, duration)
        .states.back();
  }
};

TEST_P(OpenLoop, PositiveSternPlaneDives) {
  const model::RigidState end = after(cruising(0.5, 50.0), {10.0 * kDeg, 0.0, kHold05}, 120.0);
  EXPECT_GT(end.eta(2), 50.0 + 1.0) << "z must increase";
  EXPECT_LT(end.eta(4), -1.0 * kDeg) << "nose down";
  // ...and the negative plane climbs, nose up.
  const model::RigidState up = after(cruising(0.5, 50.0), {-10.0 * kDeg, 0.0, kHold05}, 120.0);
  EXPECT_LT(up.eta(2), 50.0 - 1.0);
  EXPECT_GT(up.eta(4), 1.0 * kDeg);
}

TEST_P(OpenLoop, PositiveRudderTurnsToPort) {
  const model::RigidState end = after(cruising(1.0, 50.0), {0.0, 10.0 * kDeg, 35.4}, 60.0);
  EXPECT_LT(end.nu(5), -1e-3) << "yaw rate r";
  EXPECT_LT(end.eta(5), -5.0 * kDeg) << "heading";
  EXPECT_LT(end.eta(1), -1.0) << "drifted to port (-y)";
}

TEST_P(OpenLoop, HundredNewtonsSettleAtTheDragBalanceSpeed) {
  // (m - X_udot) u_dot = T + X_uu u|u|  =>  u_ss = sqrt(100 / 35.4) = 1.6807 m/s; from 0.5 m/s the
  // time constant near u_ss is (m - X_udot) / (2 * 35.4 * u_ss) = 20 s, so 300 s is fully settled.
  const model::RigidState end = after(cruising(0.5, 50.0), {0.0, 0.0, 100.0}, 300.0);
  EXPECT_NEAR(end.nu(0), std::sqrt(100.0 / 35.4), 1e-4);
  // The thesis' "about 60 s from 0.5 to 1.6 m/s" (model.md §2.3).
  const model::RigidState at60 = after(cruising(0.5, 50.0), {0.0, 0.0, 100.0}, 60.0);
  EXPECT_GT(at60.nu(0), 1.55);
  EXPECT_LT(at60.nu(0), 1.68);
}

TEST_P(OpenLoop, NeutralVehicleWithZeroFinsHoldsDepth) {
  for (const double thrust : {kHold05, 100.0}) {
    const model::RigidState end = after(cruising(0.5, 50.0), {0.0, 0.0, thrust}, 300.0);
    EXPECT_NEAR(end.eta(2), 50.0, 1e-6) << "thrust " << thrust;
    EXPECT_NEAR(end.eta(4), 0.0, 1e-9) << "thrust " << thrust;
    EXPECT_NEAR(end.eta(1), 0.0, 1e-6) << "thrust " << thrust;
  }
  // 8.85 N holds the thesis' 0.5 m/s.
  EXPECT_NEAR(after(cruising(0.5, 50.0), {0.0, 0.0, kHold05}, 300.0).nu(0), 0.5, 1e-3);
}

TEST_P(OpenLoop, HeavyVehicleSinksAtAboutTheCrossFlowTerminalSpeed) {
  // W - B = +22.4 N (the thesis' g = 9.81 with B = 21898 N), released at rest. Pure cross-flow drag
  // Z_w|w| would give a terminal speed sqrt(22.4 / 1200) = 0.137 m/s (model.md §1.3, §1.4). The hull
  // does not sink flat: X_ww w^2 pushes it backwards and the Munk moment M_uw u w then rocks it in
  // pitch and surge (a falling-leaf motion), so the mean rate comes out a little higher.
  model::VehicleParams heavy = divesim::testing::infante();
  heavy.delta_weight = 22.4;
  plant_ = make_plant(GetParam(), heavy, PlantOptions{});
  const double duration = 200.0;
  const model::RigidState end = after(cruising(0.0, 50.0), {}, duration);
  const double mean_rate = (end.eta(2) - 50.0) / duration;
  const double cross_flow = std::sqrt(22.4 / 1200.0);
  EXPECT_GT(mean_rate, 0.9 * cross_flow);
  EXPECT_LT(mean_rate, 1.5 * cross_flow);
}

INSTANTIATE_TEST_SUITE_P(Plants, OpenLoop, ::testing::Values("bullet", "rk4"),
                         [](const ::testing::TestParamInfo<std::string>& kind) { return kind.param; });

}  // namespace
}  // namespace divesim::physics::testing
