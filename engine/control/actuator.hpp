// The actuators between a controller's command and the water (design.md §4, docs/model.md §3):
// stern plane and rudder with a mechanical angle limit, a rate limit and a first-order lag; thrust
// with limits. Pure code on the standard library (and common's units). Each reports when it is saturated, so
// controllers can freeze integrators and adaptation (anti-windup).
#pragma once

#include "common/units.hpp"
#include "control/controller.hpp"
#include "model/types.hpp"

namespace divesim::control {

// Defaults: docs/model.md §3's common actuator (25 deg, 10 deg/s, 0.1 s).
struct FinLimits {
  double angle_limit = common::deg_to_rad(25.0);  // |delta| <= limit [rad]
  double rate_limit = common::deg_to_rad(10.0);   // |delta_dot| <= rate [rad/s]
  double lag = 0.1;                               // first-order time constant T [s]; 0 = none
  bool operator==(const FinLimits&) const = default;
};

// One control surface: delta_dot = clamp((clamp(cmd, ±limit) - delta) / T, ±rate).
// step() integrates this exactly for a command held over dt (it is piecewise linear-then-
// exponential), so the response does not depend on the physics step.
class FinActuator {
 public:
  explicit FinActuator(const FinLimits& limits = {});

  void reset(double angle = 0.0);
  // Advances dt seconds with the command held; returns the new angle [rad].
  double step(double command, double dt);

  double angle() const { return angle_; }
  const FinLimits& limits() const { return limits_; }
  bool angle_limited() const { return angle_limited_; }  // the last command was beyond the stop
  bool rate_limited() const { return rate_limited_; }    // the rate limit acted during the last step
  bool saturated() const { return angle_limited_ || rate_limited_; }

 private:
  FinLimits limits_;
  double angle_ = 0.0;
  bool angle_limited_ = false;
  bool rate_limited_ = false;
};

struct ThrustLimits {
  double min = 0.0;    // [N]
  double max = 200.0;  // [N]
  bool operator==(const ThrustLimits&) const = default;
};

// Propeller thrust is clipped to its limits; its dynamics are fast next to the vehicle's.
class ThrustActuator {
 public:
  explicit ThrustActuator(const ThrustLimits& limits = {});
  void reset(double thrust = 0.0);
  double step(double command);
  double thrust() const { return thrust_; }
  const ThrustLimits& limits() const { return limits_; }
  bool saturated() const { return saturated_; }

 private:
  ThrustLimits limits_;
  double thrust_ = 0.0;
  bool saturated_ = false;
};

// Propeller shaft speed of vehicles driven in rpm (component build-up models): the command clamped to
// [-max_rpm, max_rpm], then a first-order lag n_dot = (n_cmd - n) / T integrated exactly over each
// step. max_rpm = 0: no propeller (the applied rpm stays 0).
struct PropellerLimits {
  double max_rpm = 0.0;        // [rpm]
  double time_constant = 0.0;  // T [s]; 0 = the command at once
  bool operator==(const PropellerLimits&) const = default;
};

class PropellerActuator {
 public:
  explicit PropellerActuator(const PropellerLimits& limits = {});
  void reset(double rpm = 0.0);
  double step(double command, double dt);  // returns the applied rpm at the end of the step
  double rpm() const { return rpm_; }
  const PropellerLimits& limits() const { return limits_; }
  bool saturated() const { return saturated_; }

 private:
  PropellerLimits limits_;
  double rpm_ = 0.0;
  bool saturated_ = false;
};

struct ActuatorLimits {
  FinLimits stern, rudder;
  ThrustLimits thrust;
  PropellerLimits propeller;
  bool operator==(const ActuatorLimits&) const = default;
};

// The three actuators of the vehicle, commanded together once per physics tick.
class ActuatorSet {
 public:
  explicit ActuatorSet(const ActuatorLimits& limits = {});
  void reset(const model::ActuatorState& initial = {});
  model::ActuatorState step(const model::ActuatorState& command, double dt);
  model::ActuatorState state() const;
  ActuatorFeedback feedback() const;  // for anti-windup in the controllers

  const FinActuator& stern() const { return stern_; }
  const FinActuator& rudder() const { return rudder_; }
  const ThrustActuator& thrust() const { return thrust_; }
  const PropellerActuator& propeller() const { return propeller_; }

 private:
  FinActuator stern_, rudder_;
  ThrustActuator thrust_;
  PropellerActuator propeller_;
};

}  // namespace divesim::control
