// The Bullet world is set up so that Bullet adds nothing of its own to the motion, runs in double
// precision, and ticks exactly once per step (platform.md §7 pitfalls).
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "physics/bullet_plant.hpp"
#include "plant_runs.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing {
namespace {

TEST(BulletWorld, IsDoublePrecision) {
  EXPECT_EQ(sizeof(btScalar), sizeof(double));
  EXPECT_TRUE(btIsDoublePrecision());
  const BulletPlant plant(divesim::testing::infante(), PlantOptions{});
  EXPECT_TRUE(plant.diagnostics().double_precision);
  EXPECT_GE(plant.diagnostics().bullet_version, 283);
}

TEST(BulletWorld, AddsNoGravityDampingGyroscopicTermOrSleep) {
  const BulletDiagnostics d = BulletPlant(divesim::testing::infante(), PlantOptions{}).diagnostics();
  EXPECT_EQ(d.gravity, model::Vec3::Zero());
  EXPECT_EQ(d.linear_damping, 0.0);
  EXPECT_EQ(d.angular_damping, 0.0);
  EXPECT_FALSE(d.gyroscopic_term);
  EXPECT_FALSE(d.can_sleep);
}

TEST(BulletWorld, ExactlyOneInternalTickPerStepOverTenMinutes) {
  // 600 s at 200 Hz. With Bullet's substepping mode the double build loses a tick to rounding
  // (platform.md §7); stepSimulation(dt, 0) must give exactly one force-module call per step.
  BulletPlant plant(divesim::testing::infante(), PlantOptions{});
  model::RigidState s;
  s.eta(2) = 20.0;
  s.nu(0) = 1.0;
  plant.reset(s);
  const double dt = 0.005;
  const long n = ticks_for(600.0, dt);
  for (long k = 0; k < n; ++k) plant.step({0.0, 0.0, 35.4}, {}, dt);
  EXPECT_EQ(plant.diagnostics().ticks, 120000u);
  // Time by counting: t = N dt is 600 s exactly in the number of ticks, not an accumulated sum.
  EXPECT_EQ(static_cast<double>(plant.diagnostics().ticks) * dt, 600.0);
  // 35.4 N balances X_uu at exactly 1 m/s: the hull cruised 600 m straight and level.
  const model::RigidState end = plant.state();
  EXPECT_NEAR(end.eta(0), 600.0, 1e-6);
  EXPECT_NEAR(end.eta(2), 20.0, 1e-9);
  EXPECT_NEAR(end.nu(0), 1.0, 1e-9);
}

TEST(BulletWorld, ResetRoundTripsTheStateAndRestartsTheTickCount) {
  BulletPlant plant(divesim::testing::infante(), PlantOptions{});
  model::RigidState s;
  s.eta << 12.0, -3.0, 40.0, 0.1, -0.2, 2.5;
  s.nu << 1.2, 0.05, -0.03, 0.02, 0.01, -0.04;
  plant.step({}, {}, 0.01);
  plant.reset(s);
  EXPECT_EQ(plant.diagnostics().ticks, 0u);
  const model::RigidState back = plant.state();
  EXPECT_LT((back.eta - s.eta).norm(), 1e-12);
  EXPECT_LT((back.nu - s.nu).norm(), 1e-12);
}

TEST(BulletWorld, IsDeterministicAcrossResets) {
  BulletPlant plant(divesim::testing::infante(), PlantOptions{});
  model::RigidState s;
  s.eta(2) = 50.0;
  s.nu(0) = 0.8;
  const auto profile = [](double t) { return model::ActuatorState{0.1 * std::sin(0.1 * t), 0.05, 60.0}; };
  const Trajectory a = run(plant, s, profile, 0.005, 60.0, 1.0);
  const Trajectory b = run(plant, s, profile, 0.005, 60.0, 1.0);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    EXPECT_EQ(a.states[i].eta, b.states[i].eta) << "sample " << i;
    EXPECT_EQ(a.states[i].nu, b.states[i].nu) << "sample " << i;
  }
}

TEST(BulletWorld, RejectsBadStepsAndStates) {
  BulletPlant plant(divesim::testing::infante(), PlantOptions{});
  EXPECT_THROW(plant.step({}, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(plant.step({}, {}, -0.01), std::invalid_argument);
  EXPECT_THROW(plant.step({}, {}, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  model::RigidState bad;
  bad.nu(0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(plant.reset(bad), std::invalid_argument);
  model::VehicleParams massless = divesim::testing::infante();
  massless.mass = 0.0;
  EXPECT_THROW(BulletPlant(massless, PlantOptions{}), std::invalid_argument);
  PlantOptions flat;
  flat.hull_extents.z() = 0.0;
  EXPECT_THROW(BulletPlant(divesim::testing::infante(), flat), std::invalid_argument);
  PlantOptions bottomless;
  bottomless.seabed_depth = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BulletPlant(divesim::testing::infante(), bottomless), std::invalid_argument);
  PlantOptions bouncy;
  bouncy.seabed_restitution = 1.5;
  EXPECT_THROW(BulletPlant(divesim::testing::infante(), bouncy), std::invalid_argument);
}

}  // namespace
}  // namespace divesim::physics::testing
