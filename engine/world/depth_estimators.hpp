// Depth and depth-rate estimators. A pressure sensor gives depth with noise; differentiating it
// amplifies that noise by 1/dt, so depth controllers that use z_dot need a filter. Two filters,
// each with or without the vertical acceleration a_z (from the accelerometer, rotated to NED):
//
// Complementary filter (crossover w_c): it trusts the accelerometer above w_c and the depth sensor
// below it. e = z_m - z^.
//   With a_z and the bias integrator (third order, the baro-inertial loop; triple pole at -w_c):
//     z^' = zdot^ + 3 w_c e,  zdot^' = a_z - b^ + 3 w_c^2 e,  b^' = -w_c^3 e.
//   With a_z, no integrator (second order, double pole at -w_c):
//     z^' = zdot^ + 2 w_c e,  zdot^' = a_z + w_c^2 e;
//     a constant accelerometer bias b then leaves z^ - z = b / w_c^2 and zdot^ - zdot = 2 b / w_c.
//   Without a_z: the second-order form with a_z = 0, a critically damped tracking filter that
//     follows a constant descent rate without steady error.
//
// Kalman filter, state [z, zdot, b_a] (b_a = accelerometer bias, used only with a_z):
//   with a_z:    z' = zdot, zdot' = a_z - b_a - n_a, b_a' = n_b   (a_z as input)
//   without a_z: z' = zdot, zdot' = n (white acceleration of spectral density q)
//   measurement z_m = z + n_z, applied only when the depth sensor took a new sample.
#pragma once

#include <Eigen/Dense>

namespace divesim::world {

struct DepthEstimate {
  double z = 0.0;           // [m]
  double z_dot = 0.0;       // [m/s]
  double accel_bias = 0.0;  // estimated a_z bias [m/s^2] (with the accelerometer only)
};

struct DepthComplementaryParams {
  double crossover = 0.3;           // w_c [rad/s]
  bool estimate_accel_bias = true;  // third-order form (only with the accelerometer)
  bool operator==(const DepthComplementaryParams&) const = default;
};

class DepthComplementaryFilter {
 public:
  DepthComplementaryFilter(const DepthComplementaryParams& p, bool use_accel);
  void reset();
  // z_m: measured depth [m]; a_z: vertical NED acceleration [m/s^2] (ignored without accelerometer).
  // The first call initialises at z_m with zero rate. Throws if w_c dt > 0.2 (Euler stability).
  DepthEstimate update(double z_m, double a_z, double dt);

 private:
  DepthComplementaryParams p_;
  bool use_accel_;
  bool initialised_ = false;
  double z_ = 0.0, z_dot_ = 0.0, bias_ = 0.0;
};

struct DepthKalmanParams {
  double depth_sigma = 0.05;      // depth sensor noise [m]
  double accel_sigma = 0.01;      // accelerometer noise per sample [m/s^2] (with a_z)
  double accel_bias_walk = 1e-4;  // bias random walk [m/s^2 / sqrt(s)] (with a_z)
  // White vertical acceleration density q [m^2/s^3] (without a_z): how fast the descent rate may change.
  // 1e-6 suits INFANTE, whose fin-limited z_dot (<= 0.05 m/s at 0.5 m/s) changes over tens of seconds.
  double accel_psd = 1e-6;
  double initial_rate_sigma = 0.2;   // prior on zdot [m/s]
  double initial_bias_sigma = 0.05;  // prior on b_a [m/s^2]
  bool operator==(const DepthKalmanParams&) const = default;
};

class DepthKalmanFilter {
 public:
  DepthKalmanFilter(const DepthKalmanParams& p, bool use_accel);
  void reset();
  // fresh: z_m is a new sample (held values carry no new information). First call initialises.
  DepthEstimate update(double z_m, bool fresh, double a_z, double dt);
  const Eigen::Matrix3d& covariance() const { return cov_; }

 private:
  DepthKalmanParams p_;
  bool use_accel_;
  bool initialised_ = false;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov_ = Eigen::Matrix3d::Zero();
};

}  // namespace divesim::world
