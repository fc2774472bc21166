#include "world/pitch_estimators.hpp"

#include <cmath>
#include <stdexcept>

namespace divesim::world {

namespace {
void check_pitch_dt(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("pitch estimator: dt must be > 0");
}
}  // namespace

PitchComplementaryFilter::PitchComplementaryFilter(const PitchComplementaryParams& p) : p_(p) {
  if (!(p_.crossover > 0.0) || !std::isfinite(p_.crossover))
    throw std::invalid_argument("pitch complementary filter: crossover must be > 0 rad/s");
}

void PitchComplementaryFilter::reset() {
  initialised_ = false;
}

PitchEstimate PitchComplementaryFilter::update(double theta_m, double theta_dot_g, double dt) {
  check_pitch_dt(dt);
  if (p_.crossover * dt > 0.5)
    throw std::invalid_argument(
        "pitch complementary filter: crossover * dt must be <= 0.5 for a stable update");
  if (!initialised_) {
    theta_ = theta_m;
    bias_ = 0.0;
    initialised_ = true;
    return {theta_, bias_};
  }
  const double wc = p_.crossover;
  const double e = theta_m - theta_;
  if (p_.estimate_bias) {
    bias_ -= wc * wc * e * dt;
    theta_ += (theta_dot_g - bias_ + 2.0 * wc * e) * dt;
  } else {
    theta_ += (theta_dot_g + wc * e) * dt;
  }
  return {theta_, bias_};
}

PitchKalmanFilter::PitchKalmanFilter(const PitchKalmanParams& p) : p_(p) {
  const double vals[] = {p_.pitch_sigma, p_.gyro_sigma, p_.gyro_bias_walk, p_.initial_bias_sigma};
  for (double v : vals)
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument("pitch Kalman filter: noise parameters must be >= 0");
  if (!(p_.pitch_sigma > 0.0))
    throw std::invalid_argument("pitch Kalman filter: pitch_sigma must be > 0 rad");
}

void PitchKalmanFilter::reset() {
  initialised_ = false;
}

PitchEstimate PitchKalmanFilter::update(double theta_m, bool fresh, double theta_dot_g, double dt) {
  check_pitch_dt(dt);
  if (!initialised_) {
    x_ << theta_m, 0.0;
    cov_.setZero();
    cov_(0, 0) = p_.pitch_sigma * p_.pitch_sigma;
    cov_(1, 1) = p_.initial_bias_sigma * p_.initial_bias_sigma;
    initialised_ = true;
    return {x_(0), x_(1)};
  }
  Eigen::Matrix2d f;
  f << 1.0, -dt, 0.0, 1.0;
  x_ = f * x_ + Eigen::Vector2d(theta_dot_g * dt, 0.0);
  Eigen::Matrix2d q = Eigen::Matrix2d::Zero();
  q(0, 0) = p_.gyro_sigma * p_.gyro_sigma * dt * dt;
  q(1, 1) = p_.gyro_bias_walk * p_.gyro_bias_walk * dt;
  cov_ = f * cov_ * f.transpose() + q;
  if (fresh) {
    const double r = p_.pitch_sigma * p_.pitch_sigma;
    const Eigen::Vector2d k = cov_.col(0) / (cov_(0, 0) + r);
    x_ += k * (theta_m - x_(0));
    Eigen::Matrix2d ikh = Eigen::Matrix2d::Identity();
    ikh.col(0) -= k;
    cov_ = ikh * cov_ * ikh.transpose() + r * k * k.transpose();
  }
  return {x_(0), x_(1)};
}

}  // namespace divesim::world
