#include "world/state_estimator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace divesim::world {

EstimatorKind estimator_kind_from_name(std::string_view name) {
  if (name == "raw") return EstimatorKind::Raw;
  if (name == "complementary") return EstimatorKind::Complementary;
  if (name == "kalman") return EstimatorKind::Kalman;
  throw std::invalid_argument("unknown estimator \"" + std::string(name) +
                              "\" (expected \"raw\", \"complementary\" or \"kalman\")");
}

std::string_view estimator_kind_name(EstimatorKind kind) {
  switch (kind) {
    case EstimatorKind::Raw:
      return "raw";
    case EstimatorKind::Complementary:
      return "complementary";
    case EstimatorKind::Kalman:
      return "kalman";
  }
  return "?";
}

double vertical_acceleration(const model::Vec3& f, double phi, double theta, double gravity) {
  // Third row of R_zyx: (-sin theta, cos theta sin phi, cos theta cos phi); independent of yaw.
  return -std::sin(theta) * f.x() + std::cos(theta) * std::sin(phi) * f.y() +
         std::cos(theta) * std::cos(phi) * f.z() + gravity;
}

StateEstimator::StateEstimator(const EstimatorParams& params)
    : params_(params),
      depth_cf_(params.depth_complementary, params.use_accelerometer),
      pitch_cf_(params.pitch_complementary),
      depth_kf_(params.depth_kalman, params.use_accelerometer),
      pitch_kf_(params.pitch_kalman) {
  if (!(params_.gravity > 0.0)) throw std::invalid_argument("estimator: gravity must be > 0");
}

void StateEstimator::reset() {
  depth_cf_.reset();
  pitch_cf_.reset();
  depth_kf_.reset();
  pitch_kf_.reset();
  depth_ = {};
  pitch_ = {};
}

control::Measurement StateEstimator::update(const SensorReadings& r, double dt) {
  control::Measurement m = r.measurement();
  if (params_.kind == EstimatorKind::Raw) return m;

  const double a_z = params_.use_accelerometer
                         ? vertical_acceleration(r.specific_force(), m.phi, m.theta, params_.gravity)
                         : 0.0;
  const double theta_dot_g = m.q * std::cos(m.phi) - m.r * std::sin(m.phi);
  if (params_.kind == EstimatorKind::Complementary) {
    depth_ = depth_cf_.update(m.z, a_z, dt);
    pitch_ = pitch_cf_.update(m.theta, theta_dot_g, dt);
  } else {
    depth_ = depth_kf_.update(m.z, r.is_fresh(Channel::Depth), a_z, dt);
    pitch_ = pitch_kf_.update(m.theta, r.is_fresh(Channel::Pitch), theta_dot_g, dt);
  }
  m.z = depth_.z;
  m.z_dot = depth_.z_dot;
  m.theta = pitch_.theta;
  m.q -= pitch_.gyro_bias;
  return m;
}

}  // namespace divesim::world
