// The linearised dive plane computed from the implemented equations equals docs/model.md §1.5, and
// the thesis' printed transfer function appears when its omissions are reproduced.
#include <gtest/gtest.h>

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
