// The linearised dive plane computed from the implemented equations equals docs/model.md §1.5, and
// the thesis' printed transfer function appears when its omissions are reproduced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/hydrodynamics.hpp"
#include "model/linearization.hpp"
#include "support/infante.hpp"

namespace divesim::model {
namespace {

// Relative tolerance for the four-significant-digit numbers of model.md.
void expect_rel(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

TEST(Linearization, FullStructureSetBMatchesModelDoc) {
  // θ/δs = (−0.05235 s − 0.04714)/(s³ + 2.8053 s² + 1.3750 s + 0.13715); poles −2.212, −0.458, −0.135.
  const Hydrodynamics h(testing::infante_table_buoyancy());
  const PitchTransferFunction tf = pitch_transfer_function(linearize_dive_plane(h, 0.5));
  expect_rel(tf.b1, -0.05235, 1e-3, "b1");
  expect_rel(tf.b0, -0.04714, 1e-3, "b0");
  expect_rel(tf.a2, 2.8053, 1e-4, "a2");
  expect_rel(tf.a1, 1.3750, 1e-4, "a1");
  expect_rel(tf.a0, 0.13715, 1e-3, "a0");
  expect_rel(tf.dc_gain(), -0.344, 2e-3, "DC gain");
  const auto poles = tf.poles_real();
  expect_rel(poles[0], -2.212, 1e-3, "pole 1");
  expect_rel(poles[1], -0.458, 1e-3, "pole 2");
  expect_rel(poles[2], -0.135, 3e-3, "pole 3");
}

TEST(Linearization, ThesisStructureSetBMatchesModelDoc) {
  // Without the Z_qdot/M_wdot coupling: denominator s³ + 2.2962 s² + 1.1623 s + 0.11594 and
  // numerator slope −0.05832 (model.md §1.5), poles −1.625, −0.539, −0.132.
  VehicleParams p = testing::infante_table_buoyancy();
  p.hydro.Z_qdot = p.hydro.M_wdot = 0.0;
  const PitchTransferFunction tf = pitch_transfer_function(linearize_dive_plane(Hydrodynamics(p), 0.5));
  expect_rel(tf.a2, 2.2962, 1e-4, "a2");
  expect_rel(tf.a1, 1.1623, 1e-4, "a1");
  expect_rel(tf.a0, 0.11594, 1e-3, "a0");
  expect_rel(tf.b1, -0.05832, 1e-3, "b1");
  const auto poles = tf.poles_real();
  expect_rel(poles[0], -1.625, 1e-3, "pole 1");
  expect_rel(poles[1], -0.539, 1e-3, "pole 2");
  expect_rel(poles[2], -0.132, 5e-3, "pole 3");
}

TEST(Linearization, ThesisPrintedTransferFunctionAppearsWithItsOmissions) {
  // The thesis' sθ/δs = (−197.84 s − 86.6653)/((s + 0.4996)(s + 1.79664)) comes back when the restoring
  // moment, the Z_qdot/M_wdot coupling and the stern-plane force Z_ds are dropped, and the gain is not
  // divided by J = I_y − M_qdot = 3392.3 (model.md §1.5, §2.4 items 1 and 3).
  VehicleParams p = testing::infante_table_buoyancy();
  p.r_B.setZero();
  p.hydro.Z_qdot = p.hydro.M_wdot = 0.0;
  p.hydro.Z_ds = 0.0;
  const PitchTransferFunction tf = pitch_transfer_function(linearize_dive_plane(Hydrodynamics(p), 0.5));
  const double j = p.inertia.y() - p.hydro.M_qdot;
  EXPECT_NEAR(j, 3392.3, 1e-9);
  expect_rel(tf.b1 * j, -197.84, 1e-4, "numerator slope");
  expect_rel(tf.b0 * j, -86.6653, 1e-4, "numerator constant");
  const auto poles = tf.poles_real();
  expect_rel(poles[0], -1.79664, 1e-4, "pole 1");
  expect_rel(poles[1], -0.4996, 1e-4, "pole 2");
  EXPECT_NEAR(poles[2], 0.0, 1e-9) << "free integrator of the missing restoring moment";
}

TEST(Linearization, DepthKinematicsAndFinAuthority) {
  const Hydrodynamics h(testing::infante_table_buoyancy());
  for (double speed : {0.5, 1.0, 1.5, 2.0}) {
    const DivePlaneLinear lin = linearize_dive_plane(h, speed);
    EXPECT_DOUBLE_EQ(lin.A(3, 2), -speed);  // z_dot = w - U theta
    EXPECT_DOUBLE_EQ(lin.A(2, 1), 1.0);
    // Fin pitch authority grows with U² (model.md §2.5: 0.058 rad/s² per rad at 0.5 m/s, 0.233 at 1).
    const double authority = -lin.B(1);
    const double expected = 791.3 * speed * speed / 3392.3;
    EXPECT_NEAR(authority, expected, 0.15 * expected) << speed;  // heave coupling moves it a little
  }
}

}  // namespace
}  // namespace divesim::model

namespace divesim::model {
namespace {

TEST(Trim, InfanteAtHalfAMetrePerSecondNeedsOnlyTheDragThrust) {
  // W = B and CB straight above CG: level flight needs no fin and no pitch, and the thrust that
  // balances X_uu u|u| = -35.4 * 0.25 = -8.85 N (model.md §2.3).
  const Hydrodynamics h(testing::infante_table_buoyancy());
  const Trim t = find_trim(h, 0.5, 10.0, Propulsion::Thrust, 1e4);
  EXPECT_TRUE(t.converged) << t.residual;
  EXPECT_NEAR(t.act.thrust, 8.85, 1e-6);
  EXPECT_NEAR(t.act.stern, 0.0, 1e-9);
  EXPECT_NEAR(t.pitch, 0.0, 1e-9);
  EXPECT_NEAR(t.act.rudder, 0.0, 1e-9);
}

TEST(Trim, HeavyInfanteTrimsWithPitchAndFinAndStaysLevel) {
  // With W - B = +22.4 N (the thesis' buoyancy) the hull must make lift: nu_dot = 0 still holds at
  // the solution and the attitude is a few degrees at most (model.md §2.5: 0.9-2 deg).
  VehicleParams p = testing::infante();
  p.delta_weight = 22.4;
  const Hydrodynamics h(p);
  const Trim t = find_trim(h, 0.5, 10.0, Propulsion::Thrust, 1e4);
  EXPECT_TRUE(t.converged) << t.residual;
  EXPECT_LT(h.acceleration(t.eta(), t.nu(), t.act, Flow{}).norm(), 1e-9);
  EXPECT_GT(std::abs(t.pitch), 1e-4);
  EXPECT_LT(std::abs(t.pitch), 0.1);
  // Level flight: z_dot = -u sin(theta) + w cos(theta) = 0.
  EXPECT_NEAR(-t.speed * std::sin(t.pitch) + t.heave * std::cos(t.pitch), 0.0, 1e-12);
}

TEST(TransferFunctions, SternToPitchAtTheTrimIsModelDocSection15) {
  // The general path (trim, then stern_to_pitch) gives the same θ/δs as the structure-specific one:
  // (−0.05235 s − 0.04714)/(s³ + 2.8053 s² + 1.3750 s + 0.13715), zero −0.90, DC −0.344.
  const Hydrodynamics h(testing::infante_table_buoyancy());
  const Trim t = find_trim(h, 0.5, 10.0, Propulsion::Thrust, 1e4);
  const TransferFunction tf = stern_to_pitch(linearize_dive_plane(h, t));
  ASSERT_EQ(tf.num.size(), 2);
  ASSERT_EQ(tf.den.size(), 4);
  expect_rel(tf.num(0), -0.05235, 1e-3, "b1");
  expect_rel(tf.num(1), -0.04714, 1e-3, "b0");
  expect_rel(tf.den(1), 2.8053, 1e-4, "a2");
  expect_rel(tf.den(2), 1.3750, 1e-4, "a1");
  expect_rel(tf.den(3), 0.13715, 1e-3, "a0");
  ASSERT_EQ(tf.zeros().size(), 1u);
  expect_rel(tf.zeros()[0].real(), -0.90, 2e-3, "zero");
  ASSERT_TRUE(tf.dc_gain());
  expect_rel(*tf.dc_gain(), -0.344, 2e-3, "DC gain");
  EXPECT_EQ(tf.integrators(), 0);
}

TEST(TransferFunctions, SternToDepthIsThePitchPlantThroughTheKinematics) {
  // z/δs has the pitch plant's poles plus the integrator of z_dot = w − Uθ, and at s → 0 its
  // velocity gain s z/δs is (w/δs − U θ/δs) of the steady state.
  const Hydrodynamics h(testing::infante_table_buoyancy());
  const DivePlaneLinear lin = linearize_dive_plane(h, 0.5);
  const TransferFunction z = stern_to_depth(lin), theta = stern_to_pitch(lin);
  EXPECT_EQ(z.integrators(), 1);
  const auto pz = z.poles(), pt = theta.poles();
  ASSERT_EQ(pz.size(), 4u);
  for (const auto& p : pt) {
    EXPECT_TRUE(std::any_of(pz.begin(), pz.end(), [&](const auto& q) { return std::abs(q - p) < 1e-9; }));
  }
  // Steady state of [w q θ] under a unit δs: −A⁻¹B.
  const Eigen::Vector3d x = -lin.A.topLeftCorner<3, 3>().partialPivLu().solve(lin.B.head<3>());
  const double velocity_gain = z.num(z.num.size() - 1) / z.den(z.den.size() - 2);
  EXPECT_NEAR(velocity_gain, x(0) - 0.5 * x(2), 1e-9);
}

TEST(TransferFunctions, RudderToYawRateTurnsToPortForPositiveRudder) {
  // Positive δr gives N < 0 (model.md §1.3): the yaw rate's DC gain is negative.
  const Hydrodynamics h(testing::infante_table_buoyancy());
  const Trim t = find_trim(h, 0.5, 10.0, Propulsion::Thrust, 1e4);
  const TransferFunction r = rudder_to_yaw_rate(linearize_lateral(h, t));
  ASSERT_TRUE(r.dc_gain());
  EXPECT_LT(*r.dc_gain(), 0.0);
  for (const auto& p : r.poles()) EXPECT_LT(p.real(), 0.0);
}

TEST(TransferFunctions, StateSpaceOfAKnownSecondOrderSystem) {
  // x1' = x2, x2' = −2 x1 − 3 x2 + u, y = 5 x1: G = 5/(s² + 3 s + 2), poles −2 and −1, DC 2.5.
  Eigen::Matrix2d a;
  a << 0, 1, -2, -3;
  const TransferFunction g =
      TransferFunction::from_state_space(a, Eigen::Vector2d(0, 1), Eigen::RowVector2d(5, 0));
  ASSERT_EQ(g.num.size(), 1);
  EXPECT_NEAR(g.num(0), 5.0, 1e-12);
  EXPECT_NEAR(g.den(1), 3.0, 1e-12);
  EXPECT_NEAR(g.den(2), 2.0, 1e-12);
  EXPECT_NEAR(*g.dc_gain(), 2.5, 1e-12);
  EXPECT_NEAR(g.magnitude_db(1.0), 20 * std::log10(5.0 / std::sqrt(10.0)), 1e-9);  // |2 − 1 + 3j| = √10
  EXPECT_NEAR(g.phase_deg(1.0), -std::atan2(3.0, 1.0) * 180 / std::numbers::pi, 1e-9);
}

}  // namespace
}  // namespace divesim::model
