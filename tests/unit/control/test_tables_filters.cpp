// The plumbing the controllers share: parameter and signal tables, the exactly
// discretised critically damped filter, the Lyapunov solver and the pitch-limit schedule.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/lyapunov.hpp"
#include "control/parameter_table.hpp"
#include "control/second_order_filter.hpp"
#include "control/speed_schedule.hpp"
#include "support/error_message.hpp"

namespace divesim::control {
namespace {

using test_support::message_of;

TEST(ParameterTable, SetsGetsAndRejectsWithNameRangeAndUnit) {
  double gain = 1.0, steps = 10.0, flag = 0.0;
  ParameterTable t("demo");
  t.add("gain", "1/s", "a gain", 0.0, 5.0, &gain);
  t.add("steps", "-", "a count", 1.0, 100.0, &steps, ParamKind::Integer);
  t.add("enabled", "-", "a flag", 0.0, 1.0, &flag, ParamKind::Flag);
  t.set("gain", 2.5);
  EXPECT_EQ(gain, 2.5);
  EXPECT_EQ(t.get("gain"), 2.5);
  EXPECT_EQ(t.infos().size(), 3u);

  const std::string range = message_of([&] { t.set("gain", 7.0); });
  EXPECT_NE(range.find("demo"), std::string::npos) << range;
  EXPECT_NE(range.find("'gain'"), std::string::npos) << range;
  EXPECT_NE(range.find("[0, 5]"), std::string::npos) << range;
  EXPECT_NE(range.find("1/s"), std::string::npos) << range;
  EXPECT_EQ(gain, 2.5);  // a rejected value changes nothing

  EXPECT_EQ(message_of([&] { t.set("gian", 1.0); }), "demo: unknown parameter 'gian'; did you mean 'gain'?");
  EXPECT_EQ(message_of([&] { t.set("velocity", 1.0); }),
            "demo: unknown parameter 'velocity'");  // nothing close
  EXPECT_NE(message_of([&] { (void)t.get("step"); }).find("did you mean 'steps'"), std::string::npos);
  EXPECT_NE(message_of([&] { t.set("steps", 2.5); }).find("whole number"), std::string::npos);
  EXPECT_NE(message_of([&] { t.set("enabled", 0.5); }).find("flag"), std::string::npos);
  EXPECT_NE(message_of([&] { t.set("gain", std::nan("")); }).find("finite"), std::string::npos);
  t.set("steps", 42.0);
  t.set("enabled", 1.0);
  EXPECT_EQ(steps, 42.0);
  EXPECT_EQ(flag, 1.0);
  EXPECT_THROW(t.add("gain", "-", "twice", 0, 1, &gain), std::logic_error);
}

TEST(SignalTable, CopiesCurrentValuesInOrder) {
  double a = 1.0, b = 2.0;
  SignalTable s;
  s.add("a", "m", "first", &a);
  s.add("b", "rad", "second", &b);
  std::vector<double> out(2);
  b = 3.0;
  s.values(out);
  EXPECT_EQ(out, (std::vector<double>{1.0, 3.0}));
  std::vector<double> wrong(3);
  EXPECT_THROW(s.values(wrong), std::invalid_argument);
}

TEST(CriticallyDampedFilter, StepResponseIsExactForAnyStep) {
  // y(t) = 1 - e^{-w t} (1 + w t) for a unit step from rest, whatever the step size.
  const double w = 0.2;
  for (double dt : {0.005, 0.02, 0.5, 7.0}) {
    CriticallyDampedFilter f(w);
    double t = 0;
    while (t < 70.0 - 1e-9) {
      f.step(1.0, dt);
      t += dt;
    }
    EXPECT_NEAR(f.y(), 1.0 - std::exp(-w * t) * (1.0 + w * t), 1e-12) << dt;
    EXPECT_NEAR(f.y_dot(), w * w * t * std::exp(-w * t), 1e-12) << dt;
  }
}

TEST(Lyapunov, SolvesTheReferenceModelEquation) {
  // A_m = [[0, 1], [-w^2, -2w]] with w = 0.2: P = [[6.3, 12.5], [12.5, 32.5]] by hand.
  Eigen::MatrixXd a(2, 2);
  a << 0.0, 1.0, -0.04, -0.4;
  const Eigen::MatrixXd p = solve_lyapunov(a, Eigen::MatrixXd::Identity(2, 2));
  EXPECT_NEAR(p(0, 0), 6.3, 1e-9);
  EXPECT_NEAR(p(0, 1), 12.5, 1e-9);
  EXPECT_NEAR(p(1, 0), 12.5, 1e-9);
  EXPECT_NEAR(p(1, 1), 32.5, 1e-9);

  Eigen::MatrixXd b(3, 3);
  b << -1.0, 2.0, 0.0, -0.5, -0.3, 1.0, 0.2, 0.0, -2.0;
  Eigen::MatrixXd q(3, 3);
  q << 2.0, 0.1, 0.0, 0.1, 1.0, 0.3, 0.0, 0.3, 3.0;
  const Eigen::MatrixXd pb = solve_lyapunov(b, q);
  EXPECT_LT((b.transpose() * pb + pb * b + q).norm(), 1e-10);
  EXPECT_GT(pb.llt().info() == Eigen::Success ? 1 : 0, 0);  // positive definite

  Eigen::MatrixXd unstable(2, 2);
  unstable << 0.0, 1.0, 0.04, -0.4;
  EXPECT_THROW(solve_lyapunov(unstable, Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
}

TEST(SpeedSchedule, PitchLimitFollowsModelMdSection25) {
  const double deg = M_PI / 180.0;
  EXPECT_NEAR(pitch_limit_for_speed(0.2), 8.0 * deg, 1e-12);
  EXPECT_NEAR(pitch_limit_for_speed(0.5), 8.0 * deg, 1e-12);
  EXPECT_NEAR(pitch_limit_for_speed(1.0), 15.0 * deg, 1e-12);
  EXPECT_NEAR(pitch_limit_for_speed(1.5), 20.0 * deg, 1e-12);
  EXPECT_NEAR(pitch_limit_for_speed(2.0), 25.0 * deg, 1e-12);
  EXPECT_NEAR(pitch_limit_for_speed(5.0), 25.0 * deg, 1e-12);
  for (double u = 0.0; u < 3.0; u += 0.05)
    EXPECT_LE(pitch_limit_for_speed(u), pitch_limit_for_speed(u + 0.05));
}

}  // namespace
}  // namespace divesim::control
