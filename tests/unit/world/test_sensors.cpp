// Sensors: configured sigma and bias, reproducible noise for a seed, independent channel streams,
// sample-and-hold at the configured rate, a physically correct accelerometer.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "env_test_support.hpp"
#include "model/kinematics.hpp"
#include "stats.hpp"
#include "world/sensors.hpp"
#include "world/state_estimator.hpp"

namespace divesim::world {
namespace {

using test_support::kG;

TrueMotion still_at(double t, double depth, double theta = 0.0) {
  TrueMotion m;
  m.t = t;
  m.state.eta << 1.0, 2.0, depth, 0.0, theta, 0.3;
  return m;
}

TEST(Sensors, NoiseHasTheConfiguredSigmaAndBias) {
  SensorParams p;
  p.gravity = kG;
  p[Channel::Depth] = {.sigma = 0.05, .bias = 0.1, .rate_hz = 0.0};
  p[Channel::Pitch] = {.sigma = 0.004, .bias = -0.002, .rate_hz = 0.0};
  p[Channel::Q] = {.sigma = 0.001, .bias = 0.003, .rate_hz = 0.0};
  Rng rng(2);
  SensorSuite s(p, rng);
  const int n = 100000;
  std::vector<double> dz, dth, dq;
  for (int i = 0; i < n; ++i) {
    const SensorReadings r = s.read(still_at(0.02 * i, 7.0, 0.1));
    dz.push_back(r[Channel::Depth] - 7.0);
    dth.push_back(r[Channel::Pitch] - 0.1);
    dq.push_back(r[Channel::Q]);
  }
  const double nn = n;
  struct Case {
    const std::vector<double>* x;
    double sigma, bias;
  };
  for (const Case& c : {Case{&dz, 0.05, 0.1}, Case{&dth, 0.004, -0.002}, Case{&dq, 0.001, 0.003}}) {
    EXPECT_NEAR(testing::mean_of(*c.x), c.bias, 5.0 * c.sigma / std::sqrt(nn));
    EXPECT_NEAR(std::sqrt(testing::variance_of(*c.x)), c.sigma, 5.0 * c.sigma / std::sqrt(2.0 * nn));
  }
  // The channels left at zero noise read the truth exactly.
  const SensorReadings r = s.read(still_at(2001.0, 7.0, 0.1));
  EXPECT_EQ(r[Channel::X], 1.0);
  EXPECT_EQ(r[Channel::Yaw], 0.3);
}

TEST(Sensors, NoiseIsReproducibleAndChannelsAreIndependent) {
  SensorParams p;
  p[Channel::Depth] = {.sigma = 0.05, .bias = 0.0, .rate_hz = 0.0};
  SensorParams q = p;
  q[Channel::Pitch] = {.sigma = 0.01, .bias = 0.0, .rate_hz = 0.0};  // another channel switched on
  Rng r1(8), r2(8), r3(9);
  SensorSuite a(p, r1), b(q, r2), c(p, r3);
  bool differs = false;
  for (int i = 0; i < 200; ++i) {
    const TrueMotion m = still_at(0.02 * i, 4.0);
    const double za = a.read(m)[Channel::Depth];
    EXPECT_EQ(za, b.read(m)[Channel::Depth]);
    differs = differs || za != c.read(m)[Channel::Depth];
  }
  EXPECT_TRUE(differs);
  // reset() repeats the noise.
  std::vector<double> first;
  a.reset();
  for (int i = 0; i < 10; ++i) first.push_back(a.read(still_at(0.02 * i, 4.0))[Channel::Depth]);
  a.reset();
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(a.read(still_at(0.02 * i, 4.0))[Channel::Depth], first[static_cast<std::size_t>(i)]);
}

TEST(Sensors, SampleAndHoldAtTheConfiguredRate) {
  SensorParams p;
  p[Channel::Depth] = {.sigma = 0.05, .bias = 0.0, .rate_hz = 10.0};
  p[Channel::W] = {.sigma = 0.01, .bias = 0.0, .rate_hz = 0.0};
  Rng rng(4);
  SensorSuite s(p, rng);
  const double dt = 0.02;  // 50 Hz ticks
  int fresh_depth = 0, fresh_w = 0;
  double held = 0.0;
  for (int i = 0; i < 500; ++i) {  // 10 s
    const SensorReadings r = s.read(still_at(i * dt, 3.0));
    if (r.is_fresh(Channel::Depth)) {
      ++fresh_depth;
      EXPECT_EQ(i % 5, 0) << "a 10 Hz sample at tick " << i;
      held = r[Channel::Depth];
    } else {
      EXPECT_EQ(r[Channel::Depth], held);  // held between samples
    }
    fresh_w += r.is_fresh(Channel::W);
  }
  EXPECT_EQ(fresh_depth, 100);
  EXPECT_EQ(fresh_w, 500);
}

TEST(Sensors, AccelerometerReadsSpecificForce) {
  SensorParams p;
  p.gravity = kG;
  Rng rng(1);
  SensorSuite s(p, rng);
  // At rest and level it reads the support force: (0, 0, -g) with z down.
  SensorReadings r = s.read(still_at(0.0, 5.0));
  EXPECT_NEAR(r[Channel::AccelZ], -kG, 1e-12);
  EXPECT_NEAR(r[Channel::AccelX], 0.0, 1e-12);
  // Pitched nose up by theta: gravity appears along -x... f = -R^T (0,0,g) = (g sin(theta), ., -g
  // cos(theta)).
  r = s.read(still_at(0.1, 5.0, 0.2));
  EXPECT_NEAR(r[Channel::AccelX], kG * std::sin(0.2), 1e-12);
  EXPECT_NEAR(r[Channel::AccelZ], -kG * std::cos(0.2), 1e-12);
  EXPECT_NEAR(vertical_acceleration(r.specific_force(), 0.0, 0.2, kG), 0.0, 1e-12);
}

// The vertical acceleration recovered from the accelerometer equals the second time derivative of
// depth along the true motion (eta_dot = J(eta) nu, nu advanced with nu_dot).
TEST(Sensors, AccelerometerGivesTheDepthAcceleration) {
  TrueMotion m;
  m.state.eta << 0.0, 0.0, 10.0, 0.15, -0.25, 0.7;
  m.state.nu << 1.2, 0.1, 0.08, 0.05, -0.04, 0.03;
  m.nu_dot << 0.02, -0.01, 0.03, 0.004, 0.006, -0.002;
  const auto f = true_channel_values(m, kG);
  const double a_z = vertical_acceleration({f[12], f[13], f[14]}, m.state.eta(3), m.state.eta(4), kG);
  auto z_dot = [&](double h) {
    const model::Vec6 eta = m.state.eta + h * model::eta_dot(m.state.eta, m.state.nu);
    const model::Vec6 nu = m.state.nu + h * m.nu_dot;
    return model::eta_dot(eta, nu)(2);
  };
  const double h = 1e-5;
  EXPECT_NEAR(a_z, (z_dot(h) - z_dot(-h)) / (2.0 * h), 1e-7);
}

TEST(Sensors, MeasurementCarriesTheReadings) {
  SensorParams p;
  Rng rng(1);
  SensorSuite s(p, rng);
  TrueMotion m;
  m.t = 3.0;
  m.state.eta << 1, 2, 3, 0.1, 0.2, 0.3;
  m.state.nu << 0.5, 0.01, 0.02, 0.001, 0.002, 0.003;
  const control::Measurement c = s.read(m).measurement();
  EXPECT_EQ(c.t, 3.0);
  EXPECT_EQ(c.z, 3.0);
  EXPECT_EQ(c.theta, 0.2);
  EXPECT_EQ(c.w, 0.02);
  EXPECT_EQ(c.q, 0.002);
  EXPECT_NEAR(c.z_dot, model::eta_dot(m.state.eta, m.state.nu)(2), 1e-15);
}

TEST(Sensors, YawStaysWrapped) {
  SensorParams p;
  p[Channel::Yaw] = {.sigma = 0.0, .bias = 0.2, .rate_hz = 0.0};
  Rng rng(1);
  SensorSuite s(p, rng);
  TrueMotion m;
  m.state.eta(5) = std::numbers::pi - 0.1;
  EXPECT_NEAR(s.read(m)[Channel::Yaw], -std::numbers::pi + 0.1, 1e-12);
}

TEST(Sensors, ChannelNamesRoundTrip) {
  for (std::size_t i = 0; i < kChannelCount; ++i) {
    const auto c = static_cast<Channel>(i);
    EXPECT_EQ(channel_from_name(channel_name(c)), c);
  }
  EXPECT_THROW(channel_from_name("altitude"), std::invalid_argument);
  SensorParams bad;
  bad[Channel::Depth].sigma = -1.0;
  Rng rng(1);
  EXPECT_THROW(SensorSuite(bad, rng), std::invalid_argument);
}

}  // namespace
}  // namespace divesim::world
