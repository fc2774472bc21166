// The compensated wrench (design.md §4, derivation in engine/physics/compensated_wrench.cpp): the
// formula itself, and Bullet's rigid body really reaching the model's body-frame acceleration.
#include <gtest/gtest.h>

#include <cmath>

#include "model/hydrodynamics.hpp"
#include "model/kinematics.hpp"
#include "physics/bullet_plant.hpp"
#include "physics/compensated_wrench.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing {
namespace {

const model::Vec3 kInertia(700.0, 1700.0, 2000.0);
constexpr double kMass = 2234.5;

TEST(CompensatedWrench, WithoutRotationIsMassTimesAccelerationInWorldAxes) {
  const model::Mat3 r = model::rotation_zyx(0.1, -0.3, 1.2);
  model::Vec6 nu = model::Vec6::Zero();
  nu(0) = 1.5;  // translation only: no transport term
  model::Vec6 nu_dot;
  nu_dot << 0.1, -0.02, 0.03, 0.004, -0.005, 0.006;
  const WorldWrench w = compensated_wrench(r, nu, nu_dot, kMass, kInertia);
  EXPECT_LT((w.force - r * (kMass * nu_dot.head<3>())).norm(), 1e-9);
  EXPECT_LT((w.torque - r * kInertia.cwiseProduct(nu_dot.tail<3>())).norm(), 1e-9);
}

TEST(CompensatedWrench, SteadyTurnNeedsOnlyTheCentripetalForce) {
  // nu_dot = 0 in a level turn: constant body velocities, so the world velocity rotates and the
  // force must be m u r towards the centre, perpendicular to the velocity; no torque.
  const double u = 1.4, r_rate = -0.03, psi = 0.7;
  const model::Mat3 r = model::rotation_zyx(0.0, 0.0, psi);
  model::Vec6 nu = model::Vec6::Zero();
  nu(0) = u;
  nu(5) = r_rate;
  const WorldWrench w = compensated_wrench(r, nu, model::Vec6::Zero(), kMass, kInertia);
  EXPECT_NEAR(w.force.norm(), kMass * u * std::abs(r_rate), 1e-9);
  EXPECT_NEAR(w.force.dot(r * nu.head<3>()), 0.0, 1e-9);
  // r < 0 turns to port: the centre is on the body's -y side.
  EXPECT_GT(w.force.dot(r * model::Vec3(0, -1, 0)), 0.0);
  EXPECT_LT(w.torque.norm(), 1e-12);
}

// Bullet's realised (nu_end - nu_start)/dt against the model's nu_dot at a state with large rates in
// every axis: the mismatch must vanish linearly with dt, i.e. the wrench is exact, not approximate.
TEST(CompensatedWrench, BulletBodyReachesTheModelAccelerationToFirstOrder) {
  const model::VehicleParams params = divesim::testing::infante();
  const model::Hydrodynamics hydro(params);
  model::RigidState s;
  s.eta << 5.0, -2.0, 30.0, 0.2, -0.3, 1.0;
  s.nu << 1.5, 0.2, -0.1, 0.1, 0.08, -0.06;
  const model::ActuatorState act{0.2, -0.15, 80.0};
  model::Flow flow;
  flow.current_ned = model::Vec3(0.2, -0.1, 0.02);
  const model::Vec6 nu_dot = hydro.acceleration(s.eta, s.nu, act, flow);
  ASSERT_GT(nu_dot.norm(), 0.05);  // a state where the model really accelerates

  double err[3];
  const double dts[3] = {1e-2, 1e-3, 1e-4};
  for (int i = 0; i < 3; ++i) {
    BulletPlant plant(params, PlantOptions{});
    plant.reset(s);
    plant.step(act, flow, dts[i]);
    err[i] = (plant.last_acceleration() - nu_dot).norm();
  }
  EXPECT_NEAR(err[0] / err[1], 10.0, 1.0);
  EXPECT_NEAR(err[1] / err[2], 10.0, 1.0);
  EXPECT_LT(err[2], 1e-4 * nu_dot.norm() * 10.0);
}

}  // namespace
}  // namespace divesim::physics::testing
