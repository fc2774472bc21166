#include "control/actuator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace divesim::control {

FinActuator::FinActuator(const FinLimits& limits) : limits_(limits) {
  if (!(limits.angle_limit > 0) || !(limits.rate_limit > 0) || !(limits.lag >= 0)) {
    throw std::invalid_argument("FinActuator: angle and rate limits must be > 0 and the lag >= 0 (got " +
                                std::to_string(limits.angle_limit) + ", " +
                                std::to_string(limits.rate_limit) + ", " + std::to_string(limits.lag) + ")");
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
    throw std::invalid_argument("ThrustActuator: min thrust must not exceed max (got " +
                                std::to_string(limits.min) + " > " + std::to_string(limits.max) + ")");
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

PropellerActuator::PropellerActuator(const PropellerLimits& limits) : limits_(limits) {
  if (!(limits.max_rpm >= 0) || !(limits.time_constant >= 0)) {
    throw std::invalid_argument("PropellerActuator: max_rpm and the time constant must be >= 0 (got " +
                                std::to_string(limits.max_rpm) + ", " + std::to_string(limits.time_constant) +
                                ")");
  }
}

void PropellerActuator::reset(double rpm) {
  rpm_ = std::clamp(rpm, -limits_.max_rpm, limits_.max_rpm);
  saturated_ = false;
}

double PropellerActuator::step(double command, double dt) {
  const double target = std::clamp(command, -limits_.max_rpm, limits_.max_rpm);
  saturated_ = std::abs(command) > limits_.max_rpm;
  rpm_ = limits_.time_constant == 0.0 ? target
                                      : target + (rpm_ - target) * std::exp(-dt / limits_.time_constant);
  return rpm_;
}

ActuatorSet::ActuatorSet(const ActuatorLimits& limits)
    : stern_(limits.stern), rudder_(limits.rudder), thrust_(limits.thrust), propeller_(limits.propeller) {}

void ActuatorSet::reset(const model::ActuatorState& initial) {
  stern_.reset(initial.stern);
  rudder_.reset(initial.rudder);
  thrust_.reset(initial.thrust);
  propeller_.reset(initial.propeller_rpm);
}

model::ActuatorState ActuatorSet::step(const model::ActuatorState& command, double dt) {
  model::ActuatorState s;
  s.stern = stern_.step(command.stern, dt);
  s.rudder = rudder_.step(command.rudder, dt);
  s.thrust = thrust_.step(command.thrust);
  s.propeller_rpm = propeller_.step(command.propeller_rpm, dt);
  return s;
}

model::ActuatorState ActuatorSet::state() const {
  return {stern_.angle(), rudder_.angle(), thrust_.thrust(), propeller_.rpm()};
}

ActuatorFeedback ActuatorSet::feedback() const {
  ActuatorFeedback fb;
  fb.stern_saturated = stern_.saturated();
  fb.stern_applied = stern_.angle();
  return fb;
}

}  // namespace divesim::control
