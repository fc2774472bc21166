// Turns sensor readings into the control::Measurement a controller gets instead of the true state.
// "raw" hands the readings on as they are (z_dot from the kinematics with measured values);
// "complementary" and "kalman" replace z, z_dot, theta and q by the filters of depth_estimators.hpp and
// pitch_estimators.hpp and hand the other channels on unchanged.
#pragma once

#include <string_view>

#include "control/controller.hpp"
#include "world/depth_estimators.hpp"
#include "world/pitch_estimators.hpp"
#include "world/sensors.hpp"

namespace divesim::world {

enum class EstimatorKind { Raw, Complementary, Kalman };
EstimatorKind estimator_kind_from_name(std::string_view name);  // "raw" | "complementary" | "kalman"
std::string_view estimator_kind_name(EstimatorKind kind);

struct EstimatorParams {
  EstimatorKind kind = EstimatorKind::Raw;
  // Feed the accelerometer's vertical acceleration a_z = (R f_b)_z + g into the depth filter.
  bool use_accelerometer = true;
  double gravity = 9.81;  // [m/s^2]; use the plant's (the same g the accelerometer feels)
  DepthComplementaryParams depth_complementary;
  PitchComplementaryParams pitch_complementary;
  DepthKalmanParams depth_kalman;
  PitchKalmanParams pitch_kalman;
  bool operator==(const EstimatorParams&) const = default;
};

// Vertical NED acceleration from body specific force and attitude: a_z = (R f_b)_z + g.
double vertical_acceleration(const model::Vec3& specific_force, double phi, double theta, double gravity);

class StateEstimator {
 public:
  explicit StateEstimator(const EstimatorParams& params);

  const EstimatorParams& params() const { return params_; }
  void reset();
  control::Measurement update(const SensorReadings& readings, double dt);

  // The internals of the last update (for telemetry).
  const DepthEstimate& depth() const { return depth_; }
  const PitchEstimate& pitch() const { return pitch_; }

 private:
  EstimatorParams params_;
  DepthComplementaryFilter depth_cf_;
  PitchComplementaryFilter pitch_cf_;
  DepthKalmanFilter depth_kf_;
  PitchKalmanFilter pitch_kf_;
  DepthEstimate depth_;
  PitchEstimate pitch_;
};

}  // namespace divesim::world
