// Shared by the physics tests: drive a plant open loop through an actuator profile and compare
// trajectories. Time is counted in ticks (t = k dt), never accumulated.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "model/kinematics.hpp"
#include "physics/plant.hpp"

namespace divesim::physics::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

using Profile = std::function<model::ActuatorState(double t)>;

struct Trajectory {
  std::vector<double> t;
  std::vector<model::RigidState> states;
};

inline long ticks_for(double duration, double dt) {
  return std::lround(duration / dt);
}

// Samples the state at t = 0 and every sample_period after it (sample_period a multiple of dt).
inline Trajectory run(Plant& plant, const model::RigidState& initial, const Profile& profile, double dt,
                      double duration, double sample_period, const model::Flow& flow = {}) {
  plant.reset(initial);
  const long n = ticks_for(duration, dt);
  const long every = ticks_for(sample_period, dt);
  Trajectory out;
  out.t.push_back(0.0);
  out.states.push_back(plant.state());
  for (long k = 0; k < n; ++k) {
    plant.step(profile(static_cast<double>(k) * dt), flow, dt);
    if ((k + 1) % every == 0) {
      out.t.push_back(static_cast<double>(k + 1) * dt);
      out.states.push_back(plant.state());
    }
  }
  return out;
}

// Largest differences between two trajectories sampled at the same times.
struct TrajectoryError {
  double position = 0;  // max |p_a - p_b| [m]
  double attitude = 0;  // max angle of R_a^T R_b [rad]
  double velocity = 0;  // max |nu_a - nu_b| over all six components (mixed units, all O(1) here)
};

inline model::Mat3 attitude_of(const model::RigidState& s) {
  return model::rotation_zyx(s.eta(3), s.eta(4), s.eta(5));
}

inline TrajectoryError compare(const Trajectory& a, const Trajectory& b) {
  TrajectoryError e;
  const std::size_t n = std::min(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < n; ++i) {
    const model::RigidState& sa = a.states[i];
    const model::RigidState& sb = b.states[i];
    e.position = std::max(e.position, (sa.eta.head<3>() - sb.eta.head<3>()).norm());
    const Eigen::AngleAxisd rel(attitude_of(sa).transpose() * attitude_of(sb));
    e.attitude = std::max(e.attitude, std::abs(rel.angle()));
    e.velocity = std::max(e.velocity, (sa.nu - sb.nu).cwiseAbs().maxCoeff());
  }
  return e;
}

}  // namespace divesim::physics::testing
