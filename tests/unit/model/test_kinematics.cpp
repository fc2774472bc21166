#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/kinematics.hpp"

namespace divesim::model {
namespace {

TEST(Kinematics, RotationIsOrthonormalAndEulerRoundTrips) {
  for (double phi : {-0.7, 0.0, 0.4})
    for (double theta : {-1.2, -0.3, 0.0, 0.9})
      for (double psi : {-3.0, -1.0, 0.0, 2.5}) {
        const Mat3 r = rotation_zyx(phi, theta, psi);
        EXPECT_LT((r.transpose() * r - Mat3::Identity()).norm(), 1e-12);
        EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
        const Vec3 e = euler_zyx(r);
        EXPECT_NEAR(e(0), phi, 1e-12);
        EXPECT_NEAR(e(1), theta, 1e-12);
        EXPECT_NEAR(e(2), psi, 1e-12);
      }
}

TEST(Kinematics, DivePlaneMatchesThesisEquation25) {
  // x_dot = u cos(theta) + w sin(theta), z_dot = -u sin(theta) + w cos(theta), theta_dot = q.
  const double theta = -0.2, u = 0.5, w = 0.03, q = 0.01;
  Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  eta(4) = theta;
  nu << u, 0, w, 0, q, 0;
  const Vec6 d = eta_dot(eta, nu);
  EXPECT_NEAR(d(0), u * std::cos(theta) + w * std::sin(theta), 1e-15);
  EXPECT_NEAR(d(2), -u * std::sin(theta) + w * std::cos(theta), 1e-15);
  EXPECT_NEAR(d(4), q, 1e-15);
  EXPECT_GT(d(2), 0.0) << "nose down moving forward goes deeper";
}

TEST(Kinematics, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5 + 4 * std::numbers::pi), 0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.5 - 2 * std::numbers::pi), -0.5, 1e-12);
}

}  // namespace
}  // namespace divesim::model
