// Telemetry as a continuous function of time for the renderer: linear interpolation between recorded
// samples (frames fall between them), the propeller's spin angle integrated from thrust, and the
// trajectory's bounds for cameras and the scene.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "telemetry/telemetry.hpp"

namespace divesim::render {

class Timeline {
 public:
  // propeller_rev_per_s_at_ref: the shown spin rate at reference_thrust_N, in revolutions per second of
  // *video* time (spin ~ sqrt(thrust), as for a fixed-pitch propeller); video_speed: sim seconds per video
  // second. Showing spin in video time keeps a 3-bladed propeller below the 30 fps aliasing limit at any
  // speed. Throws std::invalid_argument when the telemetry has no samples or its times do not increase.
  explicit Timeline(const telemetry::Telemetry& telemetry, double video_speed = 1.0,
                    double propeller_rev_per_s_at_ref = 1.5, double reference_thrust_N = 10.0);

  const telemetry::Telemetry& telemetry() const { return *telemetry_; }
  double start_time() const;
  double end_time() const;

  // The state at time t (clamped to the recorded span); angles interpolate the short way round.
  telemetry::Sample at(double t) const;
  // Index of the last sample with time <= t (0 when t is before the first one).
  std::size_t index_at(double t) const;
  // Propeller shaft angle [rad] at time t.
  double propeller_angle(double t) const;

  Eigen::Vector3d min_position() const { return min_; }
  Eigen::Vector3d max_position() const { return max_; }
  double max_depth() const { return max_depth_; }  // deepest of vehicle and reference [m]

 private:
  const telemetry::Telemetry* telemetry_;
  std::vector<double> propeller_angle_;  // at each sample
  std::vector<double> spin_rate_;        // [rad per sim second] at each sample
  Eigen::Vector3d min_, max_;
  double max_depth_ = 0.0;
};

}  // namespace divesim::render
