// Depth-rate and pitch estimators converge to the truth, reduce the sensor noise, remove the gyro
// and accelerometer biases they are built to remove, and show the steady errors their structure
// predicts where they are not.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "env_test_support.hpp"
#include "stats.hpp"
#include "world/depth_estimators.hpp"
#include "world/pitch_estimators.hpp"
#include "world/state_estimator.hpp"

namespace divesim::world {
namespace {

using test_support::kG;
using testing::rms;

constexpr double kDt = 0.02;

// A descent at a constant 0.05 m/s from 5 m, like INFANTE's fin-limited dive at 0.5 m/s.
double true_depth(double t) {
  return 5.0 + 0.05 * t;
}

struct DepthRun {
  std::vector<double> z_err, rate_err, raw_err;
  double bias = 0.0;
};

// 600 s at 50 Hz; depth sigma 0.05 m every tick, accelerometer a_z = 0 + bias + accel_sigma N(0,1).
template <class Update>
DepthRun run_depth(Update update, double accel_bias, double accel_sigma, std::uint64_t seed) {
  Rng rng(seed);
  DepthRun r;
  for (int i = 0; i < 30000; ++i) {
    const double t = i * kDt;
    const double z_m = true_depth(t) + 0.05 * standard_normal(rng);
    const double a_m = accel_bias + accel_sigma * standard_normal(rng);
    const DepthEstimate e = update(z_m, a_m);
    if (t > 300.0) {  // after the transient
      r.z_err.push_back(e.z - true_depth(t));
      r.rate_err.push_back(e.z_dot - 0.05);
      r.raw_err.push_back(z_m - true_depth(t));
    }
    r.bias = e.accel_bias;
  }
  return r;
}

TEST(DepthEstimators, ComplementaryWithoutAccelerometerTracksADescent) {
  DepthComplementaryFilter f({.crossover = 0.3}, false);
  // A biased accelerometer is offered and must be ignored (use_accel = false).
  const DepthRun r = run_depth([&](double z, double a) { return f.update(z, a, kDt); }, 0.01, 0.005, 1);
  EXPECT_LT(rms(r.z_err), rms(r.raw_err) / 2.0);  // noise reduced
  EXPECT_LT(rms(r.rate_err), 0.01);               // raw differences would be 0.05 sqrt(2) / 0.02 = 3.5 m/s
  EXPECT_NEAR(testing::mean_of(r.rate_err), 0.0, 0.002);  // no lag on a ramp in steady state
}

TEST(DepthEstimators, KalmanWithoutAccelerometerTracksADescent) {
  DepthKalmanFilter f({}, false);
  const DepthRun r = run_depth([&](double z, double) { return f.update(z, true, 0.0, kDt); }, 0.0, 0.0, 2);
  EXPECT_LT(rms(r.z_err), rms(r.raw_err) / 3.0);
  EXPECT_LT(rms(r.rate_err), 0.005);
  EXPECT_NEAR(testing::mean_of(r.rate_err), 0.0, 0.002);
}

TEST(DepthEstimators, KalmanWithAccelerometerLearnsTheBias) {
  DepthKalmanFilter f({.depth_sigma = 0.05, .accel_sigma = 0.005}, true);
  const DepthRun r = run_depth([&](double z, double a) { return f.update(z, true, a, kDt); }, 0.01, 0.005, 3);
  EXPECT_NEAR(r.bias, 0.01, 0.002);
  EXPECT_LT(rms(r.z_err), rms(r.raw_err) / 3.0);
  EXPECT_LT(rms(r.rate_err), 0.005);
  // The covariance stays symmetric positive definite through 30000 updates.
  const Eigen::Matrix3d& p = f.covariance();
  EXPECT_LT((p - p.transpose()).norm(), 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p).eigenvalues().minCoeff(), 0.0);
}

TEST(DepthEstimators, ThirdOrderComplementaryLearnsTheAccelerometerBias) {
  DepthComplementaryFilter f({.crossover = 0.3, .estimate_accel_bias = true}, true);
  const DepthRun r = run_depth([&](double z, double a) { return f.update(z, a, kDt); }, 0.01, 0.005, 4);
  EXPECT_NEAR(r.bias, 0.01, 0.002);
  EXPECT_LT(rms(r.z_err), rms(r.raw_err) / 2.0);
  EXPECT_LT(rms(r.rate_err), 0.005);
  EXPECT_NEAR(testing::mean_of(r.rate_err), 0.0, 0.001);
}

// Without the bias integrator a constant accelerometer bias b leaves the second-order filter with
// e = z - z^ = -b / w_c^2 (from e'' + 2 w_c e' + w_c^2 e = -b) and zdot^ - zdot = 2 b / w_c.
TEST(DepthEstimators, SecondOrderComplementaryWithBiasedAccelerometerHasThePredictedOffsets) {
  const double wc = 1.0, b = 0.01;
  DepthComplementaryFilter f({.crossover = wc, .estimate_accel_bias = false}, true);
  const DepthRun r = run_depth([&](double z, double a) { return f.update(z, a, kDt); }, b, 0.005, 5);
  EXPECT_NEAR(testing::mean_of(r.z_err), b / (wc * wc), 0.001);
  EXPECT_NEAR(testing::mean_of(r.rate_err), 2.0 * b / wc, 0.001);
}

TEST(DepthEstimators, KalmanIgnoresHeldSamples) {
  // A 2 Hz depth sensor read at 50 Hz. Held values carry no new information: with the fresh flags
  // the filter must equal one that sees only the real samples (the constant-velocity model's
  // discretisation composes exactly), while one that takes every held value as new is overconfident.
  DepthKalmanFilter flagged({}, false), sparse({}, false), naive({}, false);
  Rng rng(6);
  double held = 0.0, est_flagged = 0.0, est_sparse = 0.0, t_sparse = 0.0;
  for (int i = 0; i <= 15000; ++i) {  // ends on a fresh sample
    const double t = i * kDt;
    const bool fresh = i % 25 == 0;
    if (fresh) held = true_depth(t) + 0.05 * standard_normal(rng);
    est_flagged = flagged.update(held, fresh, 0.0, kDt).z_dot;
    naive.update(held, true, 0.0, kDt);
    if (fresh) {
      est_sparse = sparse.update(held, true, 0.0, i == 0 ? kDt : t - t_sparse).z_dot;
      t_sparse = t;
    }
  }
  EXPECT_NEAR(est_flagged, 0.05, 0.01);
  EXPECT_NEAR(est_flagged, est_sparse, 1e-9);
  EXPECT_NEAR(flagged.covariance()(1, 1) / sparse.covariance()(1, 1), 1.0, 1e-6);
  EXPECT_LT(naive.covariance()(1, 1), 0.5 * flagged.covariance()(1, 1));
}

struct PitchRun {
  std::vector<double> err, raw_err;
  double bias = 0.0;
};

// theta = 0.1 sin(0.2 t); gyro bias 0.005 rad/s, noise 0.002; attitude noise 0.005 rad; 400 s.
template <class Update>
PitchRun run_pitch(Update update, std::uint64_t seed) {
  Rng rng(seed);
  PitchRun r;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * kDt;
    const double theta = 0.1 * std::sin(0.2 * t), rate = 0.02 * std::cos(0.2 * t);
    const double th_m = theta + 0.005 * standard_normal(rng);
    const double g_m = rate + 0.005 + 0.002 * standard_normal(rng);
    const PitchEstimate e = update(th_m, g_m);
    if (t > 200.0) {
      r.err.push_back(e.theta - theta);
      r.raw_err.push_back(th_m - theta);
    }
    r.bias = e.gyro_bias;
  }
  return r;
}

TEST(PitchEstimators, KalmanRemovesTheGyroBiasAndTheAttitudeNoise) {
  PitchKalmanFilter f({.pitch_sigma = 0.005, .gyro_sigma = 0.002});
  const PitchRun r = run_pitch([&](double th, double g) { return f.update(th, true, g, kDt); }, 6);
  EXPECT_NEAR(r.bias, 0.005, 0.001);
  EXPECT_LT(rms(r.err), rms(r.raw_err) / 3.0);
  EXPECT_NEAR(testing::mean_of(r.err), 0.0, 0.0005);
}

TEST(PitchEstimators, ComplementaryWithBiasIntegratorRemovesTheGyroBias) {
  PitchComplementaryFilter f({.crossover = 0.2, .estimate_bias = true});
  const PitchRun r = run_pitch([&](double th, double g) { return f.update(th, g, kDt); }, 7);
  EXPECT_NEAR(r.bias, 0.005, 0.001);
  EXPECT_LT(rms(r.err), rms(r.raw_err) / 2.0);
  EXPECT_NEAR(testing::mean_of(r.err), 0.0, 0.0005);
}

// First order, no bias state: theta^' = theta_dot + b + w_c (theta_m - theta^) settles at
// theta^ - theta = b / w_c. That is why the bias integrator is on by default.
TEST(PitchEstimators, ComplementaryWithoutBiasIntegratorHasThePredictedOffset) {
  const double wc = 0.5;
  PitchComplementaryFilter f({.crossover = wc, .estimate_bias = false});
  const PitchRun r = run_pitch([&](double th, double g) { return f.update(th, g, kDt); }, 8);
  EXPECT_NEAR(testing::mean_of(r.err), 0.005 / wc, 0.001);
}

// The whole chain: sensors -> estimator -> the controller's Measurement.
TEST(StateEstimator, KalmanChainBeatsTheRawSensors) {
  SensorParams sp;
  sp.gravity = kG;
  sp[Channel::Depth] = {.sigma = 0.05, .bias = 0.0, .rate_hz = 10.0};
  sp[Channel::Pitch] = {.sigma = 0.005, .bias = 0.0, .rate_hz = 10.0};
  sp[Channel::Q] = {.sigma = 0.002, .bias = 0.004, .rate_hz = 0.0};
  sp[Channel::W] = {.sigma = 0.01, .bias = 0.0, .rate_hz = 5.0};  // DVL
  sp[Channel::AccelX] = sp[Channel::AccelY] =
      sp[Channel::AccelZ] = {.sigma = 0.005, .bias = 0.0, .rate_hz = 0.0};
  Rng rng(12);
  SensorSuite sensors(sp, rng);
  EstimatorParams ep;
  ep.kind = EstimatorKind::Kalman;
  ep.gravity = kG;
  ep.depth_kalman.accel_sigma = 0.005;
  StateEstimator est(ep);
  EstimatorParams raw_p = ep;
  raw_p.kind = EstimatorKind::Raw;
  StateEstimator raw(raw_p);

  // The vehicle moves at u = 0.5 m/s pitched down by a constant 5.7 degrees: z_dot = 0.05 m/s.
  const double theta = -0.1, u = 0.5;
  std::vector<double> e_rate, e_theta, e_q, raw_rate;
  for (int i = 0; i < 20000; ++i) {
    TrueMotion m;
    m.t = i * kDt;
    m.state.eta << u * std::cos(theta) * m.t, 0.0, 5.0 - u * std::sin(theta) * m.t, 0.0, theta, 0.0;
    m.state.nu << u, 0.0, 0.0, 0.0, 0.0, 0.0;
    const SensorReadings r = sensors.read(m);
    const control::Measurement c = est.update(r, kDt);
    const control::Measurement c_raw = raw.update(r, kDt);
    EXPECT_EQ(c.u, r[Channel::U]);  // channels the filters do not touch pass through
    if (m.t > 200.0) {
      e_rate.push_back(c.z_dot - (-u * std::sin(theta)));
      e_theta.push_back(c.theta - theta);
      e_q.push_back(c.q);
      raw_rate.push_back(c_raw.z_dot - (-u * std::sin(theta)));
    }
  }
  EXPECT_LT(rms(e_rate), 0.005);
  EXPECT_LT(rms(e_theta), 0.005 / 2.0);
  EXPECT_NEAR(testing::mean_of(e_q), 0.0, 0.0005);  // the 0.004 rad/s gyro bias is gone
  EXPECT_NEAR(est.pitch().gyro_bias, 0.004, 0.001);
  // The raw z_dot = -u sin(theta_m) + w_m cos(theta_m) carries the DVL's 0.01 m/s and u times the
  // pitch noise.
  EXPECT_LT(rms(e_rate), rms(raw_rate) / 3.0);
}

TEST(StateEstimator, RawHandsTheReadingsOn) {
  SensorParams sp;
  sp[Channel::Depth].sigma = 0.1;
  Rng rng(1);
  SensorSuite sensors(sp, rng);
  StateEstimator raw(EstimatorParams{});
  TrueMotion m;
  m.state.eta(2) = 4.0;
  const SensorReadings r = sensors.read(m);
  EXPECT_EQ(raw.update(r, kDt).z, r[Channel::Depth]);
  EXPECT_EQ(estimator_kind_from_name("complementary"), EstimatorKind::Complementary);
  EXPECT_THROW(estimator_kind_from_name("ukf"), std::invalid_argument);
}

}  // namespace
}  // namespace divesim::world
