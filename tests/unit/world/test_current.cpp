// Ocean current: NED components and direction convention, depth profile, drift-based acceleration,
// reproducibility.
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.hpp"
#include "env_test_support.hpp"
#include "model/kinematics.hpp"
#include "world/current.hpp"

namespace divesim::world {
namespace {

using test_support::kPi;

CurrentParams steady(double speed, double direction, double vertical = 0.0) {
  CurrentParams p;
  p.speed.mean = speed;
  p.direction.mean = direction;
  p.vertical.mean = vertical;
  return p;
}

TEST(Current, ConstantCurrentPointsWhereItsDirectionSays) {
  Rng rng(1);
  const Current c(steady(0.3, kPi / 6.0, 0.01), rng);
  const model::Vec3 v = c.velocity_ned(7.0);
  EXPECT_NEAR(v.x(), 0.3 * std::cos(kPi / 6.0), 1e-15);  // north
  EXPECT_NEAR(v.y(), 0.3 * std::sin(kPi / 6.0), 1e-15);  // east
  EXPECT_NEAR(v.z(), 0.01, 1e-15);                       // down
  EXPECT_EQ(c.acceleration_ned(7.0), model::Vec3::Zero());
}

// docs/model.md §5: in the dive plane with psi = beta_c the body components are
// u_c = V_c cos(theta) - w_c sin(theta) and w_c,b = V_c sin(theta) + w_c cos(theta).
TEST(Current, BodyComponentsInTheDivePlaneMatchModelMd) {
  const double vc = 0.4, wc = 0.02, beta = 0.7, theta = 0.15;
  Rng rng(1);
  const Current c(steady(vc, beta, wc), rng);
  const model::Vec3 body = model::rotation_zyx(0.0, theta, beta).transpose() * c.velocity_ned(3.0);
  EXPECT_NEAR(body.x(), vc * std::cos(theta) - wc * std::sin(theta), 1e-14);
  EXPECT_NEAR(body.y(), 0.0, 1e-14);
  EXPECT_NEAR(body.z(), vc * std::sin(theta) + wc * std::cos(theta), 1e-14);
}

TEST(Current, DepthProfileInterpolatesLinearlyAndHoldsBeyondItsEnds) {
  CurrentParams p = steady(0.5, 0.0);
  p.profile = {{10.0, 1.0, 0.0}, {50.0, 0.2, 0.4}};
  Rng rng(1);
  const Current c(p, rng);
  const CurrentProfilePoint mid = c.profile_at(30.0);
  EXPECT_NEAR(mid.speed_factor, 0.6, 1e-15);
  EXPECT_NEAR(mid.direction_offset, 0.2, 1e-15);
  EXPECT_EQ(c.profile_at(0.0).speed_factor, 1.0);
  EXPECT_EQ(c.profile_at(80.0).speed_factor, 0.2);
  EXPECT_EQ(c.profile_at(80.0).direction_offset, 0.4);
  const model::Vec3 v = c.velocity_ned(30.0);
  EXPECT_NEAR(v.x(), 0.3 * std::cos(0.2), 1e-15);
  EXPECT_NEAR(v.y(), 0.3 * std::sin(0.2), 1e-15);
}

TEST(Current, RejectsAProfileThatIsNotIncreasingInDepth) {
  CurrentParams p = steady(0.5, 0.0);
  p.profile = {{10.0, 1.0, 0.0}, {10.0, 0.5, 0.0}};
  Rng rng(1);
  EXPECT_THROW(Current(p, rng), std::invalid_argument);
  p.profile = {{10.0, -1.0, 0.0}};
  EXPECT_THROW(Current(p, rng), std::invalid_argument);
}

// A current released away from its mean relaxes deterministically; its acceleration must be the time
// derivative of its velocity (what the plant's added-mass inertia uses).
TEST(Current, AccelerationIsTheDerivativeOfTheVelocity) {
  CurrentParams p = steady(0.1, 0.3, 0.0);
  p.speed.initial = 0.6;
  p.speed.mu = 0.05;
  p.direction.initial = -0.5;
  p.direction.mu = 0.02;
  p.vertical.initial = 0.05;
  p.vertical.mu = 0.1;
  p.profile = {{0.0, 1.0, 0.0}, {100.0, 0.5, 0.3}};
  Rng rng(1);
  Current c(p, rng);
  const double h = 1e-3, depth = 42.0;
  for (int i = 0; i < 5; ++i) {
    for (int k = 0; k < 1000; ++k) c.advance(0.01);
    const model::Vec3 a = c.acceleration_ned(depth);
    Current later = c;
    later.advance(h);
    // Forward difference: its O(h) error is ~ h mu^2 |v| ~ 1e-6, well inside the tolerance.
    const model::Vec3 fd = (later.velocity_ned(depth) - c.velocity_ned(depth)) / h;
    EXPECT_LT((fd - a).norm(), 1e-5 * (1.0 + a.norm())) << "fd " << fd.transpose() << " a " << a.transpose();
    EXPECT_GT(a.norm(), 1e-4);  // the test is not comparing zeros
  }
}

TEST(Current, VariationIsReproducibleForASeed) {
  CurrentParams p = steady(0.3, 1.0, 0.0);
  p.speed.sigma = 0.05;
  p.direction.sigma = 0.2;
  p.vertical.sigma = 0.01;
  Rng r1(77), r2(77), r3(78);
  Current a(p, r1), b(p, r2), c(p, r3);
  bool differs = false;
  for (int i = 0; i < 200; ++i) {
    a.advance(0.5);
    b.advance(0.5);
    c.advance(0.5);
    EXPECT_EQ(a.velocity_ned(5.0), b.velocity_ned(5.0));
    differs = differs || a.velocity_ned(5.0) != c.velocity_ned(5.0);
  }
  EXPECT_TRUE(differs);
  a.reset();
  b.reset();
  a.advance(0.5);
  b.advance(0.5);
  EXPECT_EQ(a.velocity_ned(5.0), b.velocity_ned(5.0));
}

TEST(Current, SpeedNeverGoesNegative) {
  CurrentParams p = steady(0.05, 0.0);
  p.speed.sigma = 0.1;
  p.speed.mu = 0.1;
  Rng rng(5);
  Current c(p, rng);
  for (int i = 0; i < 10000; ++i) {
    c.advance(1.0);
    ASSERT_GE(c.speed(), 0.0);
  }
}

}  // namespace
}  // namespace divesim::world
