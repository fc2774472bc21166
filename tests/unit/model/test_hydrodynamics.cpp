// Physical invariants of the 6-DOF model (design.md §5, as gz-sim tests its hydrodynamics).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "model/hydrodynamics.hpp"
#include "model/kinematics.hpp"
#include "support/infante.hpp"

namespace divesim::model {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A state an AUV meets in practice: forward speed 0.3-2.5 m/s, modest side/heave, rates and attitude.
Vec6 random_nu(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);  // values only feed assertions, not goldens
  Vec6 nu;
  nu << 1.4 + 1.1 * d(rng), 0.3 * d(rng), 0.3 * d(rng), 0.2 * d(rng), 0.15 * d(rng), 0.15 * d(rng);
  return nu;
}

Vec6 random_eta(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Vec6 eta;
  eta << 50 * d(rng), 50 * d(rng), 20 + 10 * d(rng), 0.3 * d(rng), 0.5 * d(rng), 3.0 * d(rng);
  return eta;
}

TEST(Hydrodynamics, MassMatrixIsSymmetricPositiveDefinite) {
  const Hydrodynamics h(testing::infante());
  for (const Mat6* m : {&h.mass_matrix(), &h.rigid_body_mass()}) {
    EXPECT_LT((*m - m->transpose()).norm(), 1e-12);
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(*m);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 100.0) << "smallest eigenvalue";
  }
  // Added mass alone is symmetric and positive semi-definite (an ideal fluid stores kinetic energy).
  const Eigen::SelfAdjointEigenSolver<Mat6> eig_a(h.added_mass());
  EXPECT_LT((h.added_mass() - h.added_mass().transpose()).norm(), 1e-12);
  EXPECT_GE(eig_a.eigenvalues().minCoeff(), 0.0);
  // The heave added mass is twice the body mass: the reason Bullet cannot carry it (design.md §4).
  EXPECT_NEAR(h.mass_matrix()(2, 2), 2234.5 + 4617.0, 1e-9);
  EXPECT_NEAR(h.mass_matrix()(2, 4), 1896.2, 1e-9);
}

TEST(Hydrodynamics, RefusesAnAddedMassThatIsNotSymmetric) {
  VehicleParams p = testing::infante();
  p.hydro.M_wdot = -2090.4;  // the thesis' value, with Z_qdot kept at the symmetric -1896.2
  EXPECT_THROW(Hydrodynamics{p}, std::invalid_argument);
  p = testing::infante();
  p.hydro.N_vdot = 957.0;
  EXPECT_THROW(Hydrodynamics{p}, std::invalid_argument);
}

TEST(Hydrodynamics, CoriolisMatricesAreSkewSymmetricAndDoNoWork) {
  const Hydrodynamics h(testing::infante());
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Vec6 nu = random_nu(rng);
    const Mat6 c_rb = h.rigid_coriolis_matrix(nu);
    const Mat6 c_a = h.added_coriolis_matrix(nu);
    EXPECT_LT((c_rb + c_rb.transpose()).norm(), 1e-9);
    EXPECT_LT((c_a + c_a.transpose()).norm(), 1e-9);
    EXPECT_NEAR(nu.dot(c_rb * nu), 0.0, 1e-9);
    EXPECT_NEAR(nu.dot(c_a * nu), 0.0, 1e-9);
  }
}

TEST(Hydrodynamics, TotalsAndFullAddedMassFormsGiveTheSameForces) {
  VehicleParams totals = testing::infante();
  VehicleParams full = totals;
  totals.coriolis_form = CoriolisForm::Totals;
  full.coriolis_form = CoriolisForm::FullAddedMass;
  const Hydrodynamics ht(totals), hf(full);
  std::mt19937_64 rng(11);
  Flow flow;
  flow.current_ned = Vec3(0.3, -0.2, 0.05);
  for (int i = 0; i < 200; ++i) {
    const Vec6 eta = random_eta(rng), nu = random_nu(rng);
    const ActuatorState act{0.2, -0.1, 50.0};
    const Vec6 ft = ht.wrenches(eta, nu, act, flow).total();
    const Vec6 ff = hf.wrenches(eta, nu, act, flow).total();
    EXPECT_LT((ft - ff).norm(), 1e-9 * (1.0 + ft.norm()));
  }
  // ...while they split the work differently: the full form carries the Munk moment in C_A.
  Vec6 nu = Vec6::Zero();
  nu(0) = 1.0;
  nu(2) = 0.1;
  const double munk = hf.wrenches(Vec6::Zero(), nu, {}, {}).added_coriolis(4);
  EXPECT_NEAR(munk, (-141.9 + 4617.0) * 1.0 * 0.1, 1e-9);  // (X_udot - Z_wdot)(-1) u w = +4475 u w
  EXPECT_NEAR(ht.wrenches(Vec6::Zero(), nu, {}, {}).added_coriolis(4), 0.0, 1e-12);
}

TEST(Hydrodynamics, HullDampingIsDissipative) {
  const Hydrodynamics h(testing::infante());
  // Linear lift and damping about straight flight: the symmetric part of the Jacobian of D(nu) nu must
  // be positive definite in each plane, at every forward speed (the totals keep the Munk moment inside).
  for (double speed : {0.3, 0.5, 1.0, 2.0, 2.5}) {
    Eigen::Matrix2d dive, horiz;
    const double e = 1e-6;
    auto jac = [&](int row, int col) {
      Vec6 a = Vec6::Zero(), b = Vec6::Zero();
      a(0) = b(0) = speed;
      a(col) += e;
      b(col) -= e;
      return (h.damping(a)(row) - h.damping(b)(row)) / (2 * e);
    };
    dive << jac(2, 2), jac(2, 4), jac(4, 2), jac(4, 4);
    horiz << jac(1, 1), jac(1, 5), jac(5, 1), jac(5, 5);
    for (const Eigen::Matrix2d& m : {dive, horiz}) {
      const Eigen::Matrix2d sym = 0.5 * (m + m.transpose());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(sym).eigenvalues().minCoeff(), 0.0)
          << "U = " << speed << "\n"
          << m;
    }
  }
  // Every single-axis motion loses energy to the water: nu_i * (D(nu) nu)_i > 0.
  for (int axis = 0; axis < 6; ++axis) {
    for (double s : {-0.8, -0.1, 0.1, 0.8}) {
      Vec6 nu = Vec6::Zero();
      nu(axis) = s;
      EXPECT_GT(nu.dot(h.damping(nu)), 0.0) << "axis " << axis << " speed " << s;
    }
  }
}

TEST(Hydrodynamics, RestoringIsZeroAtNeutralTrimAndStiffInPitch) {
  const Hydrodynamics h(testing::infante_table_buoyancy());
  EXPECT_LT(h.restoring(Vec6::Zero()).norm(), 1e-9);
  // Pitch and roll stiffness BG * B = 0.041 * 21898 = 897.8 N m/rad (model.md §1.3).
  Vec6 eta = Vec6::Zero();
  eta(4) = 1e-4;
  EXPECT_NEAR(h.restoring(eta)(4) / 1e-4, 897.8, 0.1);
  eta(4) = 0.0;
  eta(3) = 1e-4;
  EXPECT_NEAR(h.restoring(eta)(3) / 1e-4, 897.8, 0.1);
  // The restoring moment rights the vehicle: nose up (theta > 0) gives a nose-down moment on the RHS.
  eta(3) = 0.0;
  eta(4) = 0.2;
  EXPECT_LT(h.wrenches(eta, Vec6::Zero(), {}, {}).restoring(4), 0.0);

  // A heavy vehicle (delta W > 0) sinks: positive z force (down) on the right-hand side.
  VehicleParams heavy = testing::infante_table_buoyancy();
  heavy.delta_weight = 22.4;
  const Hydrodynamics hh(heavy);
  EXPECT_NEAR(hh.wrenches(Vec6::Zero(), Vec6::Zero(), {}, {}).restoring(2), 22.4, 1e-9);
}

TEST(Hydrodynamics, BodyAccelerationIsInvariantToPositionAndHeading) {
  const Hydrodynamics h(testing::infante());
  std::mt19937_64 rng(3);
  for (int i = 0; i < 50; ++i) {
    const Vec6 eta = random_eta(rng), nu = random_nu(rng);
    const ActuatorState act{0.1, 0.05, 30.0};
    Flow flow;
    flow.current_ned = Vec3(0.4, 0.1, 0.02);
    const Vec6 a0 = h.acceleration(eta, nu, act, flow);
    // Translate anywhere and turn the vehicle and the current together by the same yaw.
    Vec6 moved = eta;
    moved.head<3>() += Vec3(123.0, -45.0, 7.0);
    const double dpsi = 1.1;
    moved(5) += dpsi;
    Flow turned = flow;
    turned.current_ned = rotation_zyx(0, 0, dpsi) * flow.current_ned;
    const Vec6 a1 = h.acceleration(moved, nu, act, turned);
    EXPECT_LT((a0 - a1).norm(), 1e-9 * (1 + a0.norm()));
  }
}

TEST(Hydrodynamics, MovingWithTheCurrentFeelsNoWater) {
  // A hull drifting with a uniform current has nu_r = 0: no lift, drag or fin force, only hydrostatics.
  const Hydrodynamics h(testing::infante_table_buoyancy());
  Flow flow;
  flow.current_ned = Vec3(0.5, 0.0, 0.0);
  Vec6 nu = Vec6::Zero();
  nu(0) = 0.5;
  const WrenchBreakdown w = h.wrenches(Vec6::Zero(), nu, {0.3, 0.2, 0.0}, flow);
  EXPECT_LT(w.damping.norm(), 1e-12);
  EXPECT_LT(w.control.norm(), 1e-12);
  EXPECT_LT(w.added_coriolis.norm(), 1e-12);
  EXPECT_LT(h.acceleration(Vec6::Zero(), nu, {0.3, 0.2, 0.0}, flow).norm(), 1e-12);
}

TEST(Hydrodynamics, FinsActInTheThesisDirections) {
  const Hydrodynamics h(testing::infante());
  Vec6 nu = Vec6::Zero();
  nu(0) = 0.5;
  // Positive stern plane: upward stern force (Z < 0) and nose-down moment (M < 0) -> dive (model.md §1.3).
  const Vec6 s = h.control(nu, {10 * kDeg, 0, 0});
  EXPECT_LT(s(2), 0.0);
  EXPECT_LT(s(4), 0.0);
  EXPECT_NEAR(s(4), -791.3 * 0.25 * 10 * kDeg, 1e-9);
  // Positive rudder: Y > 0 and N < 0 (turn to port).
  const Vec6 r = h.control(nu, {0, 10 * kDeg, 0});
  EXPECT_GT(r(1), 0.0);
  EXPECT_LT(r(5), 0.0);
  // Thrust is along body x.
  EXPECT_NEAR(h.control(nu, {0, 0, 100.0})(0), 100.0, 1e-12);
}

TEST(Hydrodynamics, FinLiftStallsBeyondTheStallAngle) {
  const double stall = 25 * kDeg;
  EXPECT_DOUBLE_EQ(effective_fin_angle(0.2, stall), 0.2);
  EXPECT_DOUBLE_EQ(effective_fin_angle(-stall, stall), -stall);
  double prev = stall;
  for (double deg = 26; deg < 90; deg += 4) {
    const double e = effective_fin_angle(deg * kDeg, stall);
    EXPECT_LT(e, prev) << deg;
    EXPECT_GT(e, 0.0) << deg;
    EXPECT_DOUBLE_EQ(effective_fin_angle(-deg * kDeg, stall), -e);
    prev = e;
  }
  EXPECT_LT(effective_fin_angle(86 * kDeg, stall), 0.1 * stall);  // the thesis' 86 degrees: no lift
  EXPECT_DOUBLE_EQ(effective_fin_angle(90 * kDeg, stall), 0.0);
}

TEST(Hydrodynamics, HundredNewtonsOfThrustBalanceDragAtOnePointSixEight) {
  // model.md §2.3: T = 100 N drives u to sqrt(100 / 35.4) = 1.68 m/s; 8.85 N holds 0.5 m/s.
  const VehicleParams p = testing::infante();
  const Hydrodynamics h(p);
  auto surge_accel = [&](double u, double thrust) {
    Vec6 nu = Vec6::Zero();
    nu(0) = u;
    return h.acceleration(Vec6::Zero(), nu, {0, 0, thrust}, {})(0);
  };
  // The speed at which the model's surge acceleration vanishes, found by bisection on the model alone
  // (no coefficient enters): thrust exceeds drag below it and falls short above it.
  auto terminal_speed = [&](double thrust) {
    double lo = 0.0, hi = 10.0;
    EXPECT_GT(surge_accel(lo, thrust), 0.0);
    EXPECT_LT(surge_accel(hi, thrust), 0.0);
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (surge_accel(mid, thrust) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  // The model's equilibria are the ones the loaded vehicle's drag coefficient gives, u = sqrt(T / -X_uu) ...
  EXPECT_NEAR(terminal_speed(100.0), std::sqrt(100.0 / -p.hydro.X_uu), 1e-9);
  EXPECT_NEAR(terminal_speed(8.85), std::sqrt(8.85 / -p.hydro.X_uu), 1e-9);
  // ... and the figures model.md quotes for the shipped vehicle.
  EXPECT_NEAR(terminal_speed(100.0), 1.68, 0.005);
  EXPECT_NEAR(terminal_speed(8.85), 0.5, 1e-3);
  EXPECT_GT(surge_accel(0.5, 100.0), 0.0);
  EXPECT_LT(surge_accel(2.0, 100.0), 0.0);
}

}  // namespace
}  // namespace divesim::model
