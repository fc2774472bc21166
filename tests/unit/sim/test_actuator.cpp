// Stern plane / rudder and thrust: angle limit, rate limit, first-order lag (exact in dt), saturation.
#include <gtest/gtest.h>

#include <cmath>

#include "control/actuator.hpp"

namespace divesim::control {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(FinActuator, DefaultsAreModelDocsCommonActuator) {
  const FinLimits d;
  EXPECT_DOUBLE_EQ(d.angle_limit, 25 * kDeg);
  EXPECT_DOUBLE_EQ(d.rate_limit, 10 * kDeg);
  EXPECT_DOUBLE_EQ(d.lag, 0.1);
}

TEST(FinActuator, ClampsToTheAngleLimitAndSaysSo) {
  FinActuator fin;
  for (int i = 0; i < 1000; ++i) fin.step(40 * kDeg, 0.01);  // 10 s: long past the slew
  EXPECT_NEAR(fin.angle(), 25 * kDeg, 1e-12);
  EXPECT_TRUE(fin.angle_limited());
  EXPECT_TRUE(fin.saturated());
  EXPECT_FALSE(fin.rate_limited());
  fin.step(-86 * kDeg, 0.01);
  EXPECT_TRUE(fin.angle_limited());
  for (int i = 0; i < 1000; ++i) fin.step(-86 * kDeg, 0.01);
  EXPECT_NEAR(fin.angle(), -25 * kDeg, 1e-12);
}

TEST(FinActuator, SlewsAtTheRateLimit) {
  FinActuator fin;
  // A 20-degree step: the lag asks for 200 deg/s, the limit allows 10 deg/s. After 1 s: 10 degrees.
  for (int i = 0; i < 200; ++i) fin.step(20 * kDeg, 0.005);
  EXPECT_NEAR(fin.angle(), 10 * kDeg, 1e-12);
  EXPECT_TRUE(fin.rate_limited());
  EXPECT_FALSE(fin.angle_limited());
  // Slewing stops rate * T = 1 degree short of the target, at t = 1.9 s; then it is exponential.
  for (int i = 0; i < 180; ++i) fin.step(20 * kDeg, 0.005);
  EXPECT_NEAR(fin.angle(), 19 * kDeg, 1e-12);
  for (int i = 0; i < 20; ++i) fin.step(20 * kDeg, 0.005);  // one time constant more
  EXPECT_NEAR(fin.angle(), 20 * kDeg - 1 * kDeg * std::exp(-1.0), 1e-12);
  EXPECT_FALSE(fin.rate_limited());
}

TEST(FinActuator, SmallStepIsFirstOrderWithTimeConstantT) {
  FinLimits limits;
  limits.lag = 0.25;
  FinActuator fin(limits);
  // 0.5 degrees is inside the linear zone (rate * T = 2.5 degrees): a pure first-order response.
  double t = 0;
  while (t < 0.25 - 1e-12) {
    fin.step(0.5 * kDeg, 0.001);
    t += 0.001;
  }
  EXPECT_NEAR(fin.angle() / (0.5 * kDeg), 1 - std::exp(-1.0), 1e-9);  // 63.2 % after one T
  EXPECT_FALSE(fin.saturated());
}

TEST(FinActuator, DiscretisationIsExactWhateverTheStep) {
  // The same 1.2 s under a 15-degree command, in 1, 12, 120 and 1200 steps: the same angle.
  auto run = [](int steps) {
    FinActuator fin;
    fin.reset(-3 * kDeg);
    for (int i = 0; i < steps; ++i) fin.step(15 * kDeg, 1.2 / steps);
    return fin.angle();
  };
  const double reference = run(1200);
  EXPECT_NEAR(run(1), reference, 1e-12);
  EXPECT_NEAR(run(12), reference, 1e-12);
  EXPECT_NEAR(run(120), reference, 1e-12);
  // And the crossing from slew to exponential lands inside a step of 2.0 s too.
  auto run_long = [](int steps) {
    FinActuator fin;
    for (int i = 0; i < steps; ++i) fin.step(20 * kDeg, 2.0 / steps);
    return fin.angle();
  };
  EXPECT_NEAR(run_long(1), run_long(4000), 1e-12);
  EXPECT_NEAR(run_long(1), 20 * kDeg - 1 * kDeg * std::exp(-1.0), 1e-12);
}

TEST(FinActuator, WithoutLagItIsAPureRateLimit) {
  FinLimits limits;
  limits.lag = 0;
  FinActuator fin(limits);
  fin.step(5 * kDeg, 0.2);
  EXPECT_NEAR(fin.angle(), 2 * kDeg, 1e-15);
  fin.step(5 * kDeg, 1.0);  // reaches the target and stops there
  EXPECT_DOUBLE_EQ(fin.angle(), 5 * kDeg);
}

TEST(FinActuator, RefusesMeaninglessLimits) {
  EXPECT_THROW(FinActuator(FinLimits{0.0, 1.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(FinActuator(FinLimits{0.4, -1.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(FinActuator(FinLimits{0.4, 1.0, -0.1}), std::invalid_argument);
}

TEST(ThrustActuator, ClipsToItsLimitsAndSaysSo) {
  ThrustActuator thrust(ThrustLimits{-10.0, 100.0});
  EXPECT_EQ(thrust.step(50.0), 50.0);
  EXPECT_FALSE(thrust.saturated());
  EXPECT_EQ(thrust.step(150.0), 100.0);
  EXPECT_TRUE(thrust.saturated());
  EXPECT_EQ(thrust.step(-20.0), -10.0);
  EXPECT_TRUE(thrust.saturated());
  EXPECT_THROW(ThrustActuator(ThrustLimits{5.0, 1.0}), std::invalid_argument);
}

TEST(ActuatorSet, FeedbackReportsTheSternPlane) {
  ActuatorSet set;
  set.step({30 * kDeg, 0.0, 10.0}, 0.01);
  const ActuatorFeedback fb = set.feedback();
  EXPECT_TRUE(fb.stern_saturated);
  EXPECT_NEAR(fb.stern_applied, 0.1 * kDeg, 1e-15);  // 10 deg/s for 10 ms
  EXPECT_EQ(set.state().thrust, 10.0);
  set.reset();
  EXPECT_EQ(set.state().stern, 0.0);
  EXPECT_FALSE(set.feedback().stern_saturated);
}

}  // namespace
}  // namespace divesim::control
