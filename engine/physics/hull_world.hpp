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

// The seabed: Bullet's half-space plane (contacts are exact at any penetration), but with the
// bounding box of the rock below it instead of the whole space. Bullet's static plane reports an
// infinite box, so the broadphase pairs it with the hull every tick and runs the box-plane
// narrowphase even 150 m above the bottom (a sizeable part of a bare tick); with this box the pair exists
// only when the hull comes within pair_margin of the bottom.
class SeabedShape final : public btStaticPlaneShape {
 public:
  SeabedShape(double depth, double pair_margin);
  void getAabb(const btTransform& t, btVector3& aabb_min, btVector3& aabb_max) const override;

 private:
  double top_;  // NED z above which nothing can touch the seabed [m]
};

// btDiscreteDynamicsWorld without the per-tick passes that cannot change anything for the hull:
// - the damping/interpolation pass (damping is zero and no body has a motion state) and the CCD
//   predictive contacts (no body has a CCD threshold), each of which integrates the transform once
//   more (sin, cos, matrix -> quaternion, and pow for damping);
// - the collision pass (box refresh, broadphase, narrowphase) while it cannot find anything: the hull
//   alone in the world, or no pair with the seabed and the hull's box above skip_above_z (set below
//   the seabed box's top by more than a tick's travel, so the pair still forms on the tick it did);
// - the island and constraint-solver passes while there is nothing to solve (no contact manifold, no
//   constraint): Bullet's sequential-impulse solver then only adds each body's external impulse to
//   its velocity, which solve_nothing() does with the solver's own arithmetic.
// The integration itself (integrateTransforms) and the contact pipeline near the seabed are Bullet's
// own. tests/unit/physics/test_lean_dynamics_world.cpp checks the hull moves bit for bit as in a
// stock btDiscreteDynamicsWorld, far from the seabed and on it; `valgrind --tool=callgrind divesim
// run` of a 600 s closed-loop dive shows what each skipped pass costs.
class LeanDynamicsWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

  // The body whose box is watched and the NED depth above which its box finds no pair.
  void skip_collisions_above(const btCollisionObject* body, double skip_above_z) {
    watched_ = body;
    skip_above_z_ = skip_above_z;
  }
  void performDiscreteCollisionDetection() override {
    if (!collisions_impossible()) btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
  }

 protected:
  void predictUnconstraintMotion(btScalar /*dt*/) override {}
  void createPredictiveContacts(btScalar /*dt*/) override {}
  void calculateSimulationIslands() override {
    if (!nothing_to_solve()) btDiscreteDynamicsWorld::calculateSimulationIslands();
  }
  void solveConstraints(btContactSolverInfo& info) override {
    if (nothing_to_solve())
      solve_nothing(info.m_timeStep);
    else
      btDiscreteDynamicsWorld::solveConstraints(info);
  }

 private:
  // No contact manifold, no constraint, and only active dynamic bodies without Bullet's gyroscopic
  // terms (which the solver would add): the solver pass would change nothing but the velocities.
  bool nothing_to_solve() const {
    if (getNumConstraints() != 0 || m_dispatcher1->getNumManifolds() != 0) return false;
    constexpr int kGyroscopic = BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT |
                                BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                                BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY;
    for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
      const btRigidBody& body = *m_nonStaticRigidBodies[i];
      if (body.isKinematicObject() || !body.isActive() || (body.getFlags() & kGyroscopic) != 0) return false;
    }
    return true;
  }
  // What btSequentialImpulseConstraintSolver does to a body with nothing to solve: initSolverBody
  // takes the velocity and the external impulse F m^-1 dt, T I_world^-1 dt; writeBackBodies adds
  // the zero solver delta (which turns -0 into +0) and then the impulse.
  void solve_nothing(btScalar dt) {
    const btVector3 solver_delta(0, 0, 0);
    for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
      btRigidBody& body = *m_nonStaticRigidBodies[i];
      const btVector3 force_impulse = body.getTotalForce() * body.getInvMass() * dt;
      const btVector3 torque_impulse = body.getTotalTorque() * body.getInvInertiaTensorWorld() * dt;
      body.setLinearVelocity((body.getLinearVelocity() + solver_delta) + force_impulse);
      body.setAngularVelocity((body.getAngularVelocity() + solver_delta) + torque_impulse);
    }
  }
  bool collisions_impossible() const {
    if (getNumCollisionObjects() < 2) return true;
    if (watched_ == nullptr ||
        m_broadphasePairCache->getOverlappingPairCache()->getNumOverlappingPairs() != 0)
      return false;
    btVector3 lo, hi;
    watched_->getCollisionShape()->getAabb(watched_->getWorldTransform(), lo, hi);
    return hi.z() < skip_above_z_;
  }

  const btCollisionObject* watched_ = nullptr;
  double skip_above_z_ = 0.0;
};

class HullWorld {
 public:
  // mass [kg] and principal inertia [kg m^2] of the carrier body; throws std::runtime_error when
  // Bullet is not the double-precision build and std::invalid_argument on non-positive mass,
  // inertia or hull extent, or on a non-finite seabed depth, negative friction or a restitution
  // outside [0, 1].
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
  // Body-frame velocity nu only (cheaper than state(): no Euler angles).
  model::Vec6 body_velocity() const;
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
  LeanDynamicsWorld world_;
  btBoxShape hull_shape_;
  btRigidBody hull_;
  std::optional<SeabedShape> seabed_shape_;
  std::optional<btRigidBody> seabed_;
};

}  // namespace divesim::physics
