// The seabed stops the hull physically (Bullet contact), at any configured depth, without NaN or
// tunnelling at 200 Hz; above the sea surface (z < 0) nothing special happens yet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/bullet_plant.hpp"
#include "plant_runs.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing {
namespace {

constexpr double kSeabedDt = 0.005;
const model::Vec3 kHalfHull = 0.5 * PlantOptions{}.hull_extents;

// NED depth of the hull box's lowest corner.
double lowest_point(const model::RigidState& s) {
  const model::Mat3 r = attitude_of(s);
  return s.eta(2) + r.row(2).cwiseAbs().dot(kHalfHull);
}

model::VehicleParams heavy(double delta_weight) {
  model::VehicleParams p = divesim::testing::infante();
  p.delta_weight = delta_weight;
  return p;
}

struct Landing {
  double deepest = -1e9;  // deepest lowest-point reached [m]
  bool finite = true;
  model::RigidState end;
  int contacts = 0;
};

Landing land(BulletPlant& plant, const model::RigidState& s0, const model::ActuatorState& act,
             double duration) {
  plant.reset(s0);
  Landing out;
  for (long k = 0; k < ticks_for(duration, kSeabedDt); ++k) {
    plant.step(act, {}, kSeabedDt);
    const model::RigidState s = plant.state();
    out.finite = out.finite && s.eta.allFinite() && s.nu.allFinite();
    out.deepest = std::max(out.deepest, lowest_point(s));
  }
  out.end = plant.state();
  out.contacts = plant.diagnostics().seabed_contact_points;
  return out;
}

TEST(Seabed, HeavyVehicleComesToRestOnTheBottom) {
  // 500 N heavy sinks at sqrt(500 / 1200) = 0.65 m/s and lands flat.
  BulletPlant plant(heavy(500.0), PlantOptions{});
  const Landing l = land(
      plant,
      [] {
        model::RigidState s;
        s.eta(2) = 195.0;
        return s;
      }(),
      {}, 120.0);
  ASSERT_TRUE(l.finite);
  EXPECT_GT(l.contacts, 0);
  EXPECT_LT(l.deepest, 200.0 + 0.02) << "penetration";
  EXPECT_NEAR(lowest_point(l.end), 200.0, 0.02) << "resting on the bottom";
  EXPECT_LT(l.end.nu.norm(), 1e-3) << "at rest";
}

TEST(Seabed, NarrowphaseRunsOnlyNearTheBottom) {
  // The seabed's bounding box is the rock below it (hull_world.hpp), so mid-water ticks carry no
  // hull-seabed pair; the landing test above shows the pair, and the contact, appear when needed.
  BulletPlant plant(heavy(500.0), PlantOptions{});
  model::RigidState s0;
  s0.eta(2) = 150.0;
  plant.reset(s0);
  plant.step({}, {}, kSeabedDt);
  EXPECT_EQ(plant.diagnostics().broadphase_pairs, 0);
  s0.eta(2) = 199.8;  // lowest point 10 cm below the seabed
  plant.reset(s0);
  plant.step({}, {}, kSeabedDt);
  EXPECT_EQ(plant.diagnostics().broadphase_pairs, 1);
  EXPECT_GT(plant.diagnostics().seabed_contact_points, 0);
}

TEST(Seabed, PoweredDiveIntoTheBottomDoesNotTunnelOrBlowUp) {
  // Full stern plane and 100 N from 1.5 m/s: the nose ploughs into the seabed and the hull keeps
  // pushing for minutes.
  BulletPlant plant(heavy(200.0), PlantOptions{});
  model::RigidState s0;
  s0.eta(2) = 185.0;
  s0.nu(0) = 1.5;
  const Landing l = land(plant, s0, {25.0 * kDeg, 0.0, 100.0}, 300.0);
  ASSERT_TRUE(l.finite);
  EXPECT_GT(l.contacts, 0);
  EXPECT_LT(l.deepest, 200.0 + 0.05);
  EXPECT_GT(lowest_point(l.end), 200.0 - 0.05) << "still on the bottom";
}

TEST(Seabed, DepthIsConfigurableAndCanBeSwitchedOff) {
  model::RigidState s0;
  s0.eta(2) = 45.0;
  PlantOptions shallow;
  shallow.seabed_depth = 50.0;
  BulletPlant on_shelf(heavy(500.0), shallow);
  EXPECT_NEAR(lowest_point(land(on_shelf, s0, {}, 60.0).end), 50.0, 0.02);

  PlantOptions none;
  none.seabed = false;
  BulletPlant open_water(heavy(500.0), none);
  s0.eta(2) = 195.0;
  const Landing l = land(open_water, s0, {}, 60.0);
  EXPECT_GT(l.end.eta(2), 220.0) << "sank through where the seabed would be";
  EXPECT_EQ(l.contacts, 0);
}

TEST(Seabed, RisingThroughTheSurfaceStaysFinite) {
  // No surface model in the plant (the force model handles z < 0 later): a 500 N light vehicle just
  // keeps rising through z = 0 at about its cross-flow terminal speed sqrt(500 / 1200) = 0.65 m/s
  // (a little faster on average: it rocks in pitch on the way, see test_open_loop.cpp).
  BulletPlant plant(heavy(-500.0), PlantOptions{});
  model::RigidState s0;
  s0.eta(2) = 2.0;
  const double duration = 60.0;
  const Landing l = land(plant, s0, {}, duration);
  ASSERT_TRUE(l.finite);
  const double mean_rise = (s0.eta(2) - l.end.eta(2)) / duration;
  EXPECT_GT(mean_rise, 0.9 * std::sqrt(500.0 / 1200.0));
  EXPECT_LT(mean_rise, 1.5 * std::sqrt(500.0 / 1200.0));
}

}  // namespace
}  // namespace divesim::physics::testing
