// The Bullet side of the Bullet plant: a double-precision btDiscreteDynamicsWorld holding the hull
// rigid body and the static seabed plane, configured so that Bullet adds nothing of its own to the
// motion (no gravity, no damping, no gyroscopic term, no sleeping). The force module lives in
// BulletPlant; this class is also used bare by the benchmarks as the cost floor.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <optional>

#include "model/types.hpp"
#include "physics/plant_options.hpp"

namespace divesim::physics {

class HullWorld {
 public:
  // mass [kg] and principal inertia [kg m^2] of the carrier body; throws std::runtime_error when
  // Bullet is not the double-precision build and std::invalid_argument on non-positive mass or
  // inertia or a non-positive hull extent.
  HullWorld(double mass, const model::Vec3& inertia, const PlantOptions& options);
  HullWorld(const HullWorld&) = delete;
  HullWorld& operator=(const HullWorld&) = delete;
  ~HullWorld();

  btDiscreteDynamicsWorld& world() { return world_; }
  const btDiscreteDynamicsWorld& world() const { return world_; }
  btRigidBody& hull() { return hull_; }
  const btRigidBody& hull() const { return hull_; }
  double mass() const { return mass_; }
  const model::Vec3& inertia() const { return inertia_; }

  // Teleports the hull (pose and body velocities), drops old contacts and pending forces.
  void set_state(const model::RigidState& s);
  model::RigidState state() const;
  model::Mat3 body_to_world() const;
  // Contact points between hull and seabed found by the last tick (0 when clear of the bottom).
  int seabed_contact_points() const;

 private:
  double mass_;
  model::Vec3 inertia_;
  btDefaultCollisionConfiguration collision_config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  btBoxShape hull_shape_;
  btRigidBody hull_;
  std::optional<btStaticPlaneShape> seabed_shape_;
  std::optional<btRigidBody> seabed_;
};

}  // namespace divesim::physics
