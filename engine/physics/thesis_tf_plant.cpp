#include "physics/thesis_tf_plant.hpp"

#include <cmath>
#include <stdexcept>

#include "physics/plant_diverged.hpp"

namespace divesim::physics {
namespace {
constexpr double kA1 = ThesisTfPlant::kPole1 + ThesisTfPlant::kPole2;
constexpr double kA0 = ThesisTfPlant::kPole1 * ThesisTfPlant::kPole2;
}  // namespace

void ThesisTfPlant::reset(const model::RigidState& initial) {
  start_eta_ = initial.eta;
  u_ = initial.nu[0];
  // Start at rest in the filter with the given pitch rate: q = b0 x1 when x2 = 0.
  x_ << initial.nu[4] / kB0, 0.0, initial.eta[4], initial.eta[0], initial.eta[2];
  last_acceleration_.setZero();
}

ThesisTfPlant::Vec5 ThesisTfPlant::derivative(const Vec5& x, double delta) const {
  Vec5 d;
  d[0] = x[1];
  d[1] = -kA0 * x[0] - kA1 * x[1] + delta;
  d[2] = kB0 * x[0] + kB1 * x[1];  // theta_dot = q
  d[3] = u_ * std::cos(x[2]);
  d[4] = -u_ * std::sin(x[2]);
  return d;
}

void ThesisTfPlant::step(const model::ActuatorState& act, const model::Flow&, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("ThesisTfPlant::step: dt must be > 0 and finite");
  const double q0 = kB0 * x_[0] + kB1 * x_[1];
  const Vec5 k1 = derivative(x_, act.stern);
  const Vec5 k2 = derivative(x_ + 0.5 * dt * k1, act.stern);
  const Vec5 k3 = derivative(x_ + 0.5 * dt * k2, act.stern);
  const Vec5 k4 = derivative(x_ + dt * k3, act.stern);
  const Vec5 next = x_ + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  if (!next.allFinite()) throw PlantDiverged("thesis_tf plant: non-finite state");
  x_ = next;
  last_acceleration_.setZero();
  last_acceleration_[4] = (kB0 * x_[0] + kB1 * x_[1] - q0) / dt;
}

model::RigidState ThesisTfPlant::state() const {
  model::RigidState s;
  s.eta = start_eta_;
  s.eta[0] = x_[3];
  s.eta[2] = x_[4];
  s.eta[4] = x_[2];
  s.nu[0] = u_;
  s.nu[4] = kB0 * x_[0] + kB1 * x_[1];
  return s;
}

}  // namespace divesim::physics
