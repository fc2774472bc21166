// The production plant: Bullet integrates the hull (pose, velocities, seabed contact) and the force
// module, run on Bullet's pre-tick callback, applies the compensated wrench that makes the rigid
// body follow the vehicle model's acceleration (full Fossen model with added mass) (design.md §4, derivation
// in compensated_wrench.cpp). Bullet types stay out of this header.
#pragma once

#include <cstdint>
#include <memory>

#include "model/hydrodynamics.hpp"
#include "model/vehicle_model.hpp"
#include "model/vehicle_params.hpp"
#include "physics/plant.hpp"
#include "physics/plant_options.hpp"

namespace divesim::physics {

// How the Bullet world is configured, for tests and diagnostics.
struct BulletDiagnostics {
  bool double_precision = false;  // btIsDoublePrecision() and sizeof(btScalar) == 8
  int bullet_version = 0;         // btGetVersion(), e.g. 324
  std::uint64_t ticks = 0;        // internal Bullet ticks (force-module calls) since reset
  bool gyroscopic_term = true;    // any BT_ENABLE_GYROSCOPIC_FORCE_* flag set on the hull
  bool can_sleep = true;          // the hull may be deactivated by Bullet
  double linear_damping = -1, angular_damping = -1;
  model::Vec3 gravity = model::Vec3::Constant(-1);
  int seabed_contact_points = 0;  // hull-seabed contact points after the last tick
  int broadphase_pairs = 0;       // pairs Bullet runs the narrowphase on (1 only near the seabed)
};

class BulletPlant final : public Plant {
 public:
  // The coefficient-table model (model::Hydrodynamics) of these parameters.
  BulletPlant(const model::VehicleParams& params, const PlantOptions& options);
  // Any vehicle model; the carrier body takes its body_mass() and body_inertia(). Throws
  // std::invalid_argument when it is null.
  BulletPlant(std::shared_ptr<const model::VehicleModel> vehicle, const PlantOptions& options);
  ~BulletPlant() override;
  BulletPlant(const BulletPlant&) = delete;
  BulletPlant& operator=(const BulletPlant&) = delete;

  std::string_view name() const override { return "bullet"; }
  void reset(const model::RigidState& initial) override;
  // Exactly one internal Bullet tick of dt (stepSimulation(dt, 0)). Throws std::invalid_argument
  // for dt that is not positive and finite, PlantDiverged if the force module produces a
  // non-finite wrench (the Bullet world is left at the last finite state).
  void step(const model::ActuatorState& act, const model::Flow& flow, double dt) override;
  model::RigidState state() const override;
  // Mean body-frame acceleration over the last tick, (nu_end - nu_start) / dt: the force module's
  // nu_dot to O(dt) in free water, and including the seabed's contact impulses when touching.
  model::Vec6 last_acceleration() const override;

  BulletDiagnostics diagnostics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace divesim::physics
