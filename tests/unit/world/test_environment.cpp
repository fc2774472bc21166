// Environment::flow assembles current and waves into the model::Flow the plant uses; checked on its
// own and through the lead's model::Hydrodynamics (the wave wrench arrives as the external wrench,
// and a hull drifting with the water feels no hydrodynamic damping).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/units.hpp"
#include "env_test_support.hpp"
#include "model/hydrodynamics.hpp"
#include "support/infante.hpp"
#include "world/environment.hpp"

namespace divesim::world {
namespace {

using test_support::kPi;
using test_support::pose;

EnvironmentParams current_only(double speed, double direction) {
  EnvironmentParams p;
  p.current.emplace();
  p.current->speed.mean = speed;
  p.current->direction.mean = direction;
  return p;
}

TEST(Environment, CalmWaterIsStill) {
  Rng rng(1);
  const Environment env(EnvironmentParams{}, divesim::testing::infante(), rng);
  const model::Flow f = env.flow(pose(3, 4, 5), 12.0);
  EXPECT_EQ(f.current_ned, model::Vec3::Zero());
  EXPECT_EQ(f.current_accel_ned, model::Vec3::Zero());
  EXPECT_EQ(f.rotation_body, model::Vec3::Zero());
  EXPECT_EQ(f.external_wrench, model::Vec6::Zero());
  EXPECT_EQ(env.surface_elevation(1, 2, 3), 0.0);
}

TEST(Environment, CurrentAloneGivesAUniformFlow) {
  Rng rng(1);
  const Environment env(current_only(0.4, kPi / 2.0), divesim::testing::infante(), rng);
  const model::Flow f = env.flow(pose(0, 0, 10, 0.2, 1.0), 0.0);
  EXPECT_NEAR(f.current_ned.x(), 0.0, 1e-15);
  EXPECT_NEAR(f.current_ned.y(), 0.4, 1e-15);  // flowing east
  EXPECT_EQ(f.rotation_body, model::Vec3::Zero());
  EXPECT_EQ(f.external_wrench, model::Vec6::Zero());
}

TEST(Environment, WavesAddTheirOrbitalVelocityToTheCurrent) {
  EnvironmentParams p = current_only(0.2, 0.0);
  p.waves.regular.push_back({0.5, 7.0, 0.0, 0.0});
  Rng rng(1);
  const model::VehicleParams v = divesim::testing::infante();
  const Environment env(p, v, rng);
  const model::Vec6 eta = pose(5, 0, 4);
  const model::Flow f = env.flow(eta, 2.0);
  const WaveLoads loads = strip_wave_loads(
      env.hull(), {v.water_density, v.hydro.X_udot, v.hydro.Y_vdot, v.hydro.Z_wdot}, env.waves(), eta, 2.0);
  EXPECT_LT((f.current_ned - (model::Vec3(0.2, 0, 0) + loads.velocity_ned)).norm(), 1e-15);
  EXPECT_EQ(f.rotation_body, loads.rotation_body);
  EXPECT_EQ(f.external_wrench, loads.wrench_body);
  EXPECT_GT(f.external_wrench.norm(), 100.0);
  EXPECT_EQ(env.hull().x.size(), 10U);
  EXPECT_NEAR(env.hull().volume, v.mass / v.water_density, 1e-12);  // W = B
  // The wave accelerations are not in current_accel_ned (the strip added mass already holds them).
  EXPECT_EQ(f.current_accel_ned, model::Vec3::Zero());
}

TEST(Environment, FlowReachesThePlantModel) {
  EnvironmentParams p = current_only(0.3, 0.5);
  p.waves.regular.push_back({0.6, 8.0, 0.2, 1.0});
  Rng rng(3);
  const model::VehicleParams v = divesim::testing::infante();
  const Environment env(p, v, rng);
  const model::Hydrodynamics hydro(v);
  const model::Vec6 eta = pose(0, 0, 3.0, 0.05, 0.5);
  const model::Flow f = env.flow(eta, 4.0);
  // A hull moving exactly with the water (nu = nu_c) has nu_r = 0: no lift, drag or fin force.
  const model::Vec6 nu_c = hydro.current_body(eta, f);
  const model::WrenchBreakdown w = hydro.wrenches(eta, nu_c, model::ActuatorState{}, f);
  EXPECT_LT(w.damping.norm(), 1e-9);
  EXPECT_LT(w.added_coriolis.norm(), 1e-9);
  EXPECT_EQ(w.external, f.external_wrench);
}

// A hull moving into head seas meets the crests at w_e = w + k U (docs/model.md §5), seen here in the
// zero crossings of the heave force along the track.
TEST(Environment, AMovingHullSeesTheEncounterFrequency) {
  EnvironmentParams p;
  p.waves.regular.push_back({0.4, 6.0, kPi, 0.0});  // waves travelling south, hull heading north
  Rng rng(1);
  const model::VehicleParams v = divesim::testing::infante();
  const Environment env(p, v, rng);
  const double speed = 2.0, omega = 2.0 * kPi / 6.0, k = omega * omega / v.gravity;
  const double omega_e = omega + k * speed;
  int crossings = 0;
  double first = -1.0, last = -1.0, prev = env.flow(pose(0, 0, 5), 0.0).external_wrench(2);
  for (int i = 1; i <= 60000; ++i) {
    const double t = 0.005 * i;
    const double fz = env.flow(pose(speed * t, 0, 5), t).external_wrench(2);
    if ((fz > 0.0) != (prev > 0.0)) {
      ++crossings;
      if (first < 0.0) first = t;
      last = t;
    }
    prev = fz;
  }
  const double measured = kPi * (crossings - 1) / (last - first);
  EXPECT_NEAR(measured / omega_e, 1.0, 0.002);
  EXPECT_GT(std::abs(omega_e - omega) / omega, 0.15);  // 21 % above the wave's own frequency
}

TEST(Environment, ASeedFixesTheSea) {
  EnvironmentParams p;
  p.current.emplace();
  p.current->speed = {
      .mean = 0.3, .sigma = 0.05, .mu = 0.02, .lower = 0.0, .upper = 1.0, .initial = std::nan("")};
  IrregularSeaParams sea;
  sea.spectrum.kind = SpectrumKind::Jonswap;
  sea.spectrum.significant_height = 1.25;
  sea.spectrum.peak_period = 7.5;
  p.waves.irregular = sea;
  const model::VehicleParams v = divesim::testing::infante();
  Rng r1(10), r2(10), r3(11);
  Environment a(p, v, r1), b(p, v, r2), c(p, v, r3);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double t = 0.1 * i;
    a.advance(0.1);
    b.advance(0.1);
    c.advance(0.1);
    const model::Flow fa = a.flow(pose(t, 0, 2), t), fb = b.flow(pose(t, 0, 2), t),
                      fc = c.flow(pose(t, 0, 2), t);
    EXPECT_EQ(fa.current_ned, fb.current_ned);
    EXPECT_EQ(fa.external_wrench, fb.external_wrench);
    differs = differs || fa.current_ned != fc.current_ned;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.surface_elevation(3, 4, 5), b.surface_elevation(3, 4, 5));
  EXPECT_NE(a.surface_elevation(3, 4, 5), c.surface_elevation(3, 4, 5));
}

}  // namespace
}  // namespace divesim::world
