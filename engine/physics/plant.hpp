// A plant advances the vehicle by one fixed physics tick. Implementations: the Bullet hull driven by
// the force module (the production path), the RK4 reference of the same equations, and the thesis'
// printed transfer function (docs/thesis-deviations.md). The simulation loop only sees this interface.
#pragma once

#include <string_view>

#include "model/types.hpp"

namespace divesim::physics {

class Plant {
 public:
  virtual ~Plant() = default;
  virtual std::string_view name() const = 0;
  virtual void reset(const model::RigidState& initial) = 0;
  // Advance exactly one tick of dt seconds with the actuators and the water held constant over it.
  virtual void step(const model::ActuatorState& act, const model::Flow& flow, double dt) = 0;
  virtual model::RigidState state() const = 0;
  // Body-frame acceleration of the last tick (for accelerometers and diagnostics).
  virtual model::Vec6 last_acceleration() const = 0;
};

}  // namespace divesim::physics
