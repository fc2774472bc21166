#include "control/actuator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace divesim::control {

FinActuator::FinActuator(const FinLimits& limits) : limits_(limits) {
  if (!(limits.angle_limit > 0) || !(limits.rate_limit > 0) || !(limits.lag >= 0)) {
    throw std::invalid_argument("FinActuator: angle and rate limits must be > 0 and the lag >= 0 (got " +
                                std::to_string(limits.angle_limit) + ", " + std::to_string(limits.rate_limit) +
                                ", " + std::to_string(limits.lag) + ")");
  }
}

void FinActuator::reset(double angle) {
  angle_ = std::clamp(angle, -limits_.angle_limit, limits_.angle_limit);
  angle_limited_ = false;
  rate_limited_ = false;
}

double FinActuator::step(double command, double dt) {
  const double target = std::clamp(command, -limits_.angle_limit, limits_.angle_limit);
  angle_limited_ = std::abs(command) > limits_.angle_limit;
  const double error = target - angle_;
  const double distance = std::abs(error);
  const double direction = error < 0 ? -1.0 : 1.0;
  const double rate = limits_.rate_limit;
  const double T = limits_.lag;

  // The lag asks for |error| / T; the rate limit caps it until |error| has shrunk to rate * T. So
  // the surface first slews at the rate limit for t1, then decays exponentially for dt - t1.
  const double linear_zone = rate * T;
  if (distance > linear_zone) {
    const double t1 = (distance - linear_zone) / rate;
    rate_limited_ = true;
    if (t1 >= dt || T == 0.0) {
      const double travel = std::min(rate * dt, distance);  // T = 0: a pure rate limit, never past the target
      angle_ += direction * travel;
      return angle_;
    }
    angle_ = target - direction * linear_zone * std::exp(-(dt - t1) / T);
    return angle_;
  }
  rate_limited_ = false;
  if (T == 0.0) {
    angle_ = target;
  } else {
    angle_ = target - error * std::exp(-dt / T);
  }
  return angle_;
}

ThrustActuator::ThrustActuator(const ThrustLimits& limits) : limits_(limits) {
  if (!(limits.min <= limits.max)) {
    throw std::invalid_argument("ThrustActuator: min thrust must not exceed max (got " + std::to_string(limits.min) +
                                " > " + std::to_string(limits.max) + ")");
  }
}

void ThrustActuator::reset(double thrust) {
  thrust_ = std::clamp(thrust, limits_.min, limits_.max);
  saturated_ = false;
}

double ThrustActuator::step(double command) {
  thrust_ = std::clamp(command, limits_.min, limits_.max);
  saturated_ = command < limits_.min || command > limits_.max;
  return thrust_;
}

ActuatorSet::ActuatorSet(const ActuatorLimits& limits)
    : stern_(limits.stern), rudder_(limits.rudder), thrust_(limits.thrust) {}

void ActuatorSet::reset(const model::ActuatorState& initial) {
  stern_.reset(initial.stern);
  rudder_.reset(initial.rudder);
  thrust_.reset(initial.thrust);
}

model::ActuatorState ActuatorSet::step(const model::ActuatorState& command, double dt) {
  model::ActuatorState s;
  s.stern = stern_.step(command.stern, dt);
  s.rudder = rudder_.step(command.rudder, dt);
  s.thrust = thrust_.step(command.thrust);
  return s;
}

model::ActuatorState ActuatorSet::state() const { return {stern_.angle(), rudder_.angle(), thrust_.thrust()}; }

ActuatorFeedback ActuatorSet::feedback() const {
  ActuatorFeedback fb;
  fb.stern_saturated = stern_.saturated();
  fb.stern_applied = stern_.angle();
  return fb;
}

}  // namespace divesim::control
