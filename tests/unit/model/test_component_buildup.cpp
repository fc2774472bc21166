// Physical invariants of the component build-up model with REMUS 100's values, and the signs of
// its inputs in DiveSim's conventions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "model/component_buildup.hpp"
#include "model/hydrodynamics.hpp"
#include "model/remus100.hpp"
#include "support/infante.hpp"

namespace divesim::model::buildup_tests {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Vec6 random_nu(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Vec6 nu;
  nu << 1.3 + 1.2 * d(rng), 0.3 * d(rng), 0.3 * d(rng), 0.3 * d(rng), 0.2 * d(rng), 0.2 * d(rng);
  return nu;
}

Vec6 cruise() {
  Vec6 nu = Vec6::Zero();
  nu(0) = 1.5;
  return nu;
}

TEST(ComponentBuildup, Remus100MassIsThatOfMss) {
  const ComponentBuildup m(remus100_params());
  EXPECT_NEAR(m.body_mass(), 31.9, 0.05);  // remus100.m: "the mass of the vehicle is 31.9 kg"
  EXPECT_DOUBLE_EQ(m.weight(), m.buoyancy());
  EXPECT_GT(m.body_inertia().minCoeff(), 0.0);
}

TEST(ComponentBuildup, MassMatrixIsSymmetricPositiveDefinite) {
  const ComponentBuildup m(remus100_params());
  for (const Mat6* mm : {&m.mass_matrix(), &m.rigid_body_mass(), &m.added_mass()}) {
    EXPECT_LT((*mm - mm->transpose()).norm(), 1e-12);
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(*mm);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
  // The CG offset couples surge with pitch and sway with roll in M_RB: M_15 = m z_G, M_24 = -m z_G.
  EXPECT_NEAR(m.rigid_body_mass()(0, 4), m.body_mass() * 0.02, 1e-12);
  EXPECT_NEAR(m.rigid_body_mass()(1, 3), -m.body_mass() * 0.02, 1e-12);
}

TEST(ComponentBuildup, CoriolisMatricesAreSkewSymmetricAndPowerNeutral) {
  const ComponentBuildup m(remus100_params());
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Vec6 nu = random_nu(rng);
    const Mat6 c_rb = m.rigid_coriolis_matrix(nu.tail<3>());
    const Mat6 c_a = m.added_coriolis_matrix(nu);
    EXPECT_LT((c_rb + c_rb.transpose()).norm(), 1e-12);
    EXPECT_LT((c_a + c_a.transpose()).norm(), 1e-12);
    EXPECT_NEAR(nu.dot(c_rb * nu), 0.0, 1e-12);
    EXPECT_NEAR(nu.dot(c_a * nu), 0.0, 1e-12);
  }
}

TEST(ComponentBuildup, PitchAndYawMunkTermsAreDropped) {
  const ComponentBuildup m(remus100_params());
  Vec6 nu = Vec6::Zero();
  nu << 1.5, 0.1, 0.1, 0.0, 0.0, 0.0;
  const Vec6 f = -m.added_coriolis_matrix(nu) * nu;
  EXPECT_EQ(f(4), 0.0);  // no Munk moment in pitch from u w
  EXPECT_EQ(f(5), 0.0);  // nor in yaw from u v
  ComponentBuildupParams p = remus100_params();
  p.drop_pitch_yaw_munk = false;
  const ComponentBuildup full(p);
  const Vec6 g = -full.added_coriolis_matrix(nu) * nu;
  // The full C_A has the destabilising Munk moment (X_udot - Z_wdot) u w: nose up for w > 0.
  const double a11 = full.added_mass()(0, 0), a33 = full.added_mass()(2, 2);
  EXPECT_NEAR(g(4), (a33 - a11) * nu(0) * nu(2), 1e-12);
}

TEST(ComponentBuildup, RestoringIsZeroAtLevelTrimAndRights) {
  const ComponentBuildup m(remus100_params());
  for (const double psi : {0.0, 1.0, -2.5}) {
    Vec6 eta = Vec6::Zero();
    eta(2) = 10.0;
    eta(5) = psi;
    EXPECT_LT(m.restoring(eta).norm(), 1e-12);
  }
  Vec6 eta = Vec6::Zero();
  eta(3) = 10.0 * kDeg;
  eta(4) = 10.0 * kDeg;
  const Vec6 g = -m.restoring(eta);  // right-hand side
  EXPECT_LT(g(3), 0.0);              // rolled to starboard: rights to port
  EXPECT_LT(g(4), 0.0);              // nose up: pitches the nose down
  EXPECT_NEAR(g(4), -m.weight() * 0.02 * std::sin(10.0 * kDeg), 1e-9);
}

TEST(ComponentBuildup, HullForcesAreDissipative) {
  const ComponentBuildup m(remus100_params());
  std::mt19937_64 rng(11);
  for (int i = 0; i < 500; ++i) {
    const Vec6 nu = random_nu(rng);
    EXPECT_LT(nu.dot(m.hull_forces(nu, nu)), 0.0) << "nu = " << nu.transpose();
  }
}

TEST(ComponentBuildup, PositiveRudderTurnsToPort) {
  const ComponentBuildup m(remus100_params());
  ActuatorState act;
  act.rudder = 10.0 * kDeg;
  act.propeller_rpm = 1300.0;
  const Vec6 nu = cruise();
  const Vec6 tau = m.control(nu, nu, act);
  EXPECT_GT(tau(1), 0.0);                                            // tail pushed to starboard
  EXPECT_LT(tau(5), 0.0);                                            // nose to port
  EXPECT_LT(m.acceleration(Vec6::Zero(), nu, act, Flow{})(5), 0.0);  // r_dot < 0: r goes negative
}

TEST(ComponentBuildup, PositiveSternPlaneDives) {
  const ComponentBuildup m(remus100_params());
  ActuatorState act;
  act.stern = 10.0 * kDeg;
  const Vec6 nu = cruise();
  const Vec6 tau = m.control(nu, nu, act);
  EXPECT_LT(tau(2), 0.0);  // tail lifted
  EXPECT_LT(tau(4), 0.0);  // nose down
}

TEST(ComponentBuildup, FinsAndPropellerSaturate) {
  const ComponentBuildup m(remus100_params());
  const Vec6 nu = cruise();
  ActuatorState at_limit, beyond;
  at_limit.stern = 20.0 * kDeg;
  at_limit.propeller_rpm = 1525.0;
  beyond.stern = 35.0 * kDeg;
  beyond.propeller_rpm = 3000.0;
  EXPECT_EQ(m.control(nu, nu, at_limit), m.control(nu, nu, beyond));
}

TEST(ComponentBuildup, PropellerPushesAndBrakes) {
  const ComponentBuildup m(remus100_params());
  const Vec6 nu = cruise();
  ActuatorState ahead, astern, stopped;
  ahead.propeller_rpm = 1300.0;
  astern.propeller_rpm = -1300.0;
  EXPECT_GT(m.control(nu, nu, ahead)(0), 0.0);
  EXPECT_GT(m.control(nu, nu, ahead)(3), 0.0);  // shaft torque reacts in roll
  EXPECT_LT(m.control(nu, nu, astern)(0), 0.0);
  EXPECT_EQ(m.control(nu, nu, stopped)(0), 0.0);
  // Thrust falls with advance speed (K_T decreases along J).
  Vec6 fast = nu;
  fast(0) = 2.5;
  EXPECT_LT(m.control(fast, nu, ahead)(0), m.control(nu, nu, ahead)(0));
  // The thrust-driven model ignores the shaft speed.
  ActuatorState thrust_only;
  thrust_only.thrust = 100.0;
  ActuatorState with_rpm = thrust_only;
  with_rpm.propeller_rpm = 1300.0;
  const Hydrodynamics infante(testing::infante());
  EXPECT_EQ(infante.acceleration(Vec6::Zero(), nu, thrust_only, Flow{}),
            infante.acceleration(Vec6::Zero(), nu, with_rpm, Flow{}));
}

TEST(ComponentBuildup, CurrentActsThroughTheRelativeVelocity) {
  const ComponentBuildup m(remus100_params());
  // Drifting with a 0.3 m/s current towards 45 deg (heading 45 deg): nu_r = 0, so no hull force,
  // and the body velocity keeps turning with the vehicle only.
  Vec6 eta = Vec6::Zero();
  eta(5) = 45.0 * kDeg;
  Flow flow;
  flow.current_ned = Vec3(0.3 * std::cos(eta(5)), 0.3 * std::sin(eta(5)), 0.0);
  const Vec6 nu_c = m.current_body(eta, flow);
  EXPECT_NEAR(nu_c(0), 0.3, 1e-15);
  EXPECT_NEAR(nu_c(1), 0.0, 1e-15);
  EXPECT_LT(m.acceleration(eta, nu_c, ActuatorState{}, flow).norm(), 1e-12);
  // MSS's rule: the current enters the body frame through the yaw angle only.
  Vec6 pitched = eta;
  pitched(4) = 20.0 * kDeg;
  EXPECT_EQ(m.current_body(pitched, flow), nu_c);
}

TEST(ComponentBuildup, AccelerationSolvesTheWrenchesWithTheMassMatrix) {
  const ComponentBuildup m(remus100_params());
  std::mt19937_64 rng(3);
  Flow flow;
  flow.current_ned = Vec3(0.2, -0.1, 0.02);
  ActuatorState act;
  act.stern = 5.0 * kDeg;
  act.rudder = -3.0 * kDeg;
  act.propeller_rpm = 1200.0;
  for (int i = 0; i < 50; ++i) {
    Vec6 eta = Vec6::Zero();
    eta.tail<3>() = 0.4 * random_nu(rng).tail<3>();
    const Vec6 nu = random_nu(rng);
    const WrenchBreakdown w = m.wrenches(eta, nu, act, flow);
    const Vec6 nu_dot = m.acceleration(eta, nu, act, flow);
    EXPECT_LT((m.mass_matrix() * nu_dot - w.total()).norm(), 1e-9);
    // The water's inertia is the whole mass times nu_c_dot: nu_dot = nu_c_dot + nu_r_dot.
    EXPECT_LT((w.current_inertia - m.mass_matrix() * m.current_rate(eta, nu, flow)).norm(), 1e-12);
  }
}

TEST(ComponentBuildup, CrossFlowStationsAreFixedAndSymmetric) {
  const CrossFlowDrag cf(1.6, 0.19, 1025.0, 1e-6, 20);
  ASSERT_EQ(cf.stations().size(), 21u);
  EXPECT_DOUBLE_EQ(cf.stations().front(), -0.8);
  EXPECT_NEAR(cf.stations().back(), 0.8, 1e-15);
  // Subcritical at 0.05 m/s (Re = 8e4), supercritical past the drag crisis at 0.5 m/s (Re = 8e5).
  EXPECT_GT(cf.section_drag_coefficient(0.05), 0.7);
  EXPECT_LT(cf.section_drag_coefficient(0.5), 0.3);
}

TEST(ComponentBuildup, RejectsGeometryWithoutStiffness) {
  ComponentBuildupParams p = remus100_params();
  p.r_G = Vec3::Zero();
  EXPECT_THROW(ComponentBuildup{p}, std::invalid_argument);
}

}  // namespace
}  // namespace divesim::model::buildup_tests
