// Pitch and pitch-rate estimators from an attitude sensor (noisy, unbiased: an AHRS or inclinometer)
// and a rate gyro (quiet but biased). The gyros give the Euler rate
//   theta_dot_g = q_m cos(phi_m) - r_m sin(phi_m)      (docs/model.md §2.1, J_2 row 2)
// whose bias b is estimated and removed; the pitch rate handed on is q^ = q_m - b^ (the bias is
// estimated on the Euler rate, which is q's own bias when the roll is small, as for INFANTE).
//
// Complementary filter (crossover w_c, critically damped, with bias):
//   e = theta_m - theta^,  theta^' = theta_dot_g - b^ + 2 w_c e,  b^' = -w_c^2 e;
//   without bias estimation the first-order form theta^' = theta_dot_g + w_c e.
// Kalman filter, state [theta, b]: theta' = theta_dot_g - b - n_g, b' = n_b; measurement
//   theta_m = theta + n_theta, applied only on a new attitude sample.
#pragma once

#include <Eigen/Dense>

namespace divesim::world {

struct PitchEstimate {
  double theta = 0.0;      // [rad]
  double gyro_bias = 0.0;  // b^ [rad/s]
};

struct PitchComplementaryParams {
  double crossover = 0.5;     // w_c [rad/s]
  bool estimate_bias = true;  // second-order form with the gyro-bias integrator
  bool operator==(const PitchComplementaryParams&) const = default;
};

class PitchComplementaryFilter {
 public:
  explicit PitchComplementaryFilter(const PitchComplementaryParams& p);
  void reset();
  // theta_m [rad]; theta_dot_g: Euler pitch rate from the gyros [rad/s]. First call initialises.
  PitchEstimate update(double theta_m, double theta_dot_g, double dt);

 private:
  PitchComplementaryParams p_;
  bool initialised_ = false;
  double theta_ = 0.0, bias_ = 0.0;
};

struct PitchKalmanParams {
  double pitch_sigma = 0.005;        // attitude sensor noise [rad]
  double gyro_sigma = 0.002;         // gyro noise per sample [rad/s]
  double gyro_bias_walk = 1e-5;      // bias random walk [rad/s / sqrt(s)]
  double initial_bias_sigma = 0.01;  // prior on b [rad/s]
  bool operator==(const PitchKalmanParams&) const = default;
};

class PitchKalmanFilter {
 public:
  explicit PitchKalmanFilter(const PitchKalmanParams& p);
  void reset();
  PitchEstimate update(double theta_m, bool fresh, double theta_dot_g, double dt);
  const Eigen::Matrix2d& covariance() const { return cov_; }

 private:
  PitchKalmanParams p_;
  bool initialised_ = false;
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_ = Eigen::Matrix2d::Zero();
};

}  // namespace divesim::world
