#include "world/depth_estimators.hpp"

#include <cmath>
#include <stdexcept>

namespace divesim::world {

namespace {
void check_depth_dt(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("depth estimator: dt must be > 0");
}
}  // namespace

DepthComplementaryFilter::DepthComplementaryFilter(const DepthComplementaryParams& p, bool use_accel)
    : p_(p), use_accel_(use_accel) {
  if (!(p_.crossover > 0.0) || !std::isfinite(p_.crossover))
    throw std::invalid_argument("depth complementary filter: crossover must be > 0 rad/s");
}

void DepthComplementaryFilter::reset() {
  initialised_ = false;
}

DepthEstimate DepthComplementaryFilter::update(double z_m, double a_z, double dt) {
  check_depth_dt(dt);
  if (p_.crossover * dt > 0.2)
    throw std::invalid_argument(
        "depth complementary filter: crossover * dt must be <= 0.2 for a stable update");
  if (!initialised_) {
    z_ = z_m;
    z_dot_ = 0.0;
    bias_ = 0.0;
    initialised_ = true;
    return {z_, z_dot_, bias_};
  }
  const double wc = p_.crossover;
  const double e = z_m - z_;
  const double a = use_accel_ ? a_z : 0.0;
  // Semi-implicit Euler: bias, then rate, then position, each with the freshest value.
  if (use_accel_ && p_.estimate_accel_bias) {
    bias_ -= wc * wc * wc * e * dt;
    z_dot_ += (a - bias_ + 3.0 * wc * wc * e) * dt;
    z_ += (z_dot_ + 3.0 * wc * e) * dt;
  } else {
    z_dot_ += (a + wc * wc * e) * dt;
    z_ += (z_dot_ + 2.0 * wc * e) * dt;
  }
  return {z_, z_dot_, bias_};
}

DepthKalmanFilter::DepthKalmanFilter(const DepthKalmanParams& p, bool use_accel)
    : p_(p), use_accel_(use_accel) {
  const double vals[] = {p_.depth_sigma, p_.accel_sigma,        p_.accel_bias_walk,
                         p_.accel_psd,   p_.initial_rate_sigma, p_.initial_bias_sigma};
  for (double v : vals)
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument("depth Kalman filter: noise parameters must be >= 0");
  if (!(p_.depth_sigma > 0.0)) throw std::invalid_argument("depth Kalman filter: depth_sigma must be > 0 m");
}

void DepthKalmanFilter::reset() {
  initialised_ = false;
}

DepthEstimate DepthKalmanFilter::update(double z_m, bool fresh, double a_z, double dt) {
  check_depth_dt(dt);
  if (!initialised_) {
    x_ << z_m, 0.0, 0.0;
    cov_.setZero();
    cov_(0, 0) = p_.depth_sigma * p_.depth_sigma;
    cov_(1, 1) = p_.initial_rate_sigma * p_.initial_rate_sigma;
    if (use_accel_) cov_(2, 2) = p_.initial_bias_sigma * p_.initial_bias_sigma;
    initialised_ = true;
    return {x_(0), x_(1), x_(2)};
  }
  // Prediction.
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 1) = dt;
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  if (use_accel_) {
    f(0, 2) = -0.5 * dt * dt;
    f(1, 2) = -dt;
    const Eigen::Vector3d g(0.5 * dt * dt, dt, 0.0);  // how the a_z input enters
    x_ = f * x_ + g * a_z;
    q = p_.accel_sigma * p_.accel_sigma * g * g.transpose();
    q(2, 2) = p_.accel_bias_walk * p_.accel_bias_walk * dt;
  } else {
    x_ = f * x_;
    const double s = p_.accel_psd;
    q(0, 0) = s * dt * dt * dt / 3.0;
    q(0, 1) = q(1, 0) = s * dt * dt / 2.0;
    q(1, 1) = s * dt;
  }
  cov_ = f * cov_ * f.transpose() + q;
  // Correction with H = [1 0 0].
  if (fresh) {
    const double s = cov_(0, 0) + p_.depth_sigma * p_.depth_sigma;
    const Eigen::Vector3d k = cov_.col(0) / s;
    x_ += k * (z_m - x_(0));
    // Joseph form keeps the covariance symmetric positive semi-definite in long runs.
    Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity();
    ikh.col(0) -= k;
    cov_ = ikh * cov_ * ikh.transpose() + p_.depth_sigma * p_.depth_sigma * k * k.transpose();
  }
  return {x_(0), x_(1), x_(2)};
}

}  // namespace divesim::world
