#include "physics/hull_world.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/kinematics.hpp"
#include "physics/bullet_convert.hpp"

namespace divesim::physics {
namespace {

// Everything is validated in the first member initialiser, before any body joins the world: a
// constructor that threw later would destroy bodies still registered with the world.
double validated_mass(double mass, const model::Vec3& inertia, const PlantOptions& options) {
  if (!btIsDoublePrecision() || sizeof(btScalar) != sizeof(double)) {
    throw std::runtime_error(
        "Bullet is not the double-precision build (link bullet-float64 with -DBT_USE_DOUBLE_PRECISION)");
  }
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    throw std::invalid_argument("hull mass must be positive and finite, got " + std::to_string(mass));
  }
  if (!(inertia.minCoeff() > 0.0) || !inertia.allFinite()) {
    throw std::invalid_argument("hull inertia must be three positive finite moments");
  }
  if (!(options.hull_extents.minCoeff() > 0.0) || !options.hull_extents.allFinite()) {
    throw std::invalid_argument("hull_extents must be three positive finite lengths");
  }
  if (options.seabed) {
    if (!std::isfinite(options.seabed_depth)) throw std::invalid_argument("seabed_depth must be finite");
    if (!(options.seabed_friction >= 0.0) || !std::isfinite(options.seabed_friction)) {
      throw std::invalid_argument("seabed_friction must be finite and >= 0");
    }
    if (!(options.seabed_restitution >= 0.0) || !(options.seabed_restitution <= 1.0)) {
      throw std::invalid_argument("seabed_restitution must be in [0, 1]");
    }
  }
  return mass;
}

btRigidBody::btRigidBodyConstructionInfo hull_info(double mass, const model::Vec3& inertia,
                                                   btCollisionShape* shape) {
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, bt_vector(inertia));
  // Bullet adds nothing to the motion: the force module carries all hydrodynamic damping.
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_additionalDamping = false;
  // Bullet combines contact materials as products; with 1 here the seabed's friction and
  // restitution are those of the contact.
  info.m_friction = 1.0;
  info.m_restitution = 1.0;
  return info;
}

// Hull speeds are a few m/s, i.e. centimetres per tick; the pair is formed well before contact.
constexpr double kSeabedPairMargin = 0.5;  // [m]
// The collision pass is skipped while the hull's box is this far above the seabed box's top: more
// than Bullet's contact threshold, the broadphase's box margin and any tick's travel together.
constexpr double kCollisionPassSlack = 1.0;  // [m]

}  // namespace

// NED: the plane's normal points up (-z); Bullet's plane n.x = c is solid on the -n side, so with
// c = -depth everything deeper than the seabed is rock.
SeabedShape::SeabedShape(double depth, double pair_margin)
    : btStaticPlaneShape(btVector3(0, 0, -1), -depth), top_(depth - pair_margin) {}

void SeabedShape::getAabb(const btTransform& /*t: the seabed body is never moved*/, btVector3& aabb_min,
                          btVector3& aabb_max) const {
  aabb_min = btVector3(-BT_LARGE_FLOAT, -BT_LARGE_FLOAT, top_);
  aabb_max = btVector3(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
}

HullWorld::HullWorld(double mass, const model::Vec3& inertia, const PlantOptions& options)
    : mass_(validated_mass(mass, inertia, options)),
      inertia_(inertia),
      dispatcher_(&collision_config_),
      world_(&dispatcher_, &broadphase_, &solver_, &collision_config_),
      hull_shape_(bt_vector(0.5 * options.hull_extents)),
      hull_(hull_info(mass_, inertia_, &hull_shape_)) {
  // Gravity and buoyancy are in the model's restoring force g(eta); Bullet's would count W twice.
  world_.setGravity(btVector3(0, 0, 0));

  // Fossen's C_RB(nu) nu (inside the model's nu_dot) already holds omega x (I omega).
  hull_.setFlags(hull_.getFlags() &
                 ~(BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                   BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY));
  // No continuous collision: at a few m/s the hull moves centimetres per tick, and the half-space
  // seabed catches any penetration. Without CCD the broadphase box is the current pose only, which
  // is what LeanDynamicsWorld's skipped interpolation pass relies on.
  hull_.setCcdMotionThreshold(0.0);
  world_.getDispatchInfo().m_useContinuous = false;
  // A vehicle drifting slowly at constant depth must never be frozen by Bullet's sleeping logic.
  hull_.setActivationState(DISABLE_DEACTIVATION);
  hull_.setSleepingThresholds(0.0, 0.0);
  world_.addRigidBody(&hull_);
  // The seabed never moves: refresh only the hull's bounding box each tick.
  world_.setForceUpdateAllAabbs(false);

  if (options.seabed) {
    seabed_shape_.emplace(options.seabed_depth, kSeabedPairMargin);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, &*seabed_shape_);
    info.m_friction = options.seabed_friction;
    info.m_restitution = options.seabed_restitution;
    seabed_.emplace(info);
    world_.addRigidBody(&*seabed_);
    world_.skip_collisions_above(&hull_, options.seabed_depth - kSeabedPairMargin - kCollisionPassSlack);
  }
}

HullWorld::~HullWorld() {
  if (seabed_) world_.removeRigidBody(&*seabed_);
  world_.removeRigidBody(&hull_);
}

void HullWorld::set_state(const model::RigidState& s) {
  const model::Mat3 r = model::rotation_zyx(s.eta(3), s.eta(4), s.eta(5));
  btTransform tf;
  tf.setOrigin(bt_vector(s.eta.head<3>()));
  tf.setBasis(bt_matrix(r));
  // setCenterOfMassTransform (unlike setWorldTransform) also refreshes the world inverse inertia,
  // which the compensated torque relies on.
  hull_.setCenterOfMassTransform(tf);
  hull_.setLinearVelocity(bt_vector(r * s.nu.head<3>()));
  hull_.setAngularVelocity(bt_vector(r * s.nu.tail<3>()));
  hull_.setInterpolationLinearVelocity(hull_.getLinearVelocity());
  hull_.setInterpolationAngularVelocity(hull_.getAngularVelocity());
  hull_.clearForces();
  // Contacts cached at the old pose would push the teleported hull.
  if (hull_.getBroadphaseHandle() != nullptr) {
    world_.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(hull_.getBroadphaseHandle(),
                                                                           &dispatcher_);
  }
  solver_.reset();
}

model::Mat3 HullWorld::body_to_world() const {
  return eigen_matrix(hull_.getCenterOfMassTransform().getBasis());
}

model::RigidState HullWorld::state() const {
  const btTransform& tf = hull_.getCenterOfMassTransform();
  const model::Mat3 r = eigen_matrix(tf.getBasis());
  model::RigidState s;
  s.eta.head<3>() = eigen_vector(tf.getOrigin());
  s.eta.tail<3>() = model::euler_zyx(r);
  s.nu.head<3>() = r.transpose() * eigen_vector(hull_.getLinearVelocity());
  s.nu.tail<3>() = r.transpose() * eigen_vector(hull_.getAngularVelocity());
  return s;
}

model::Vec6 HullWorld::body_velocity() const {
  const model::Mat3 r = eigen_matrix(hull_.getCenterOfMassTransform().getBasis());
  model::Vec6 nu;
  nu.head<3>() = r.transpose() * eigen_vector(hull_.getLinearVelocity());
  nu.tail<3>() = r.transpose() * eigen_vector(hull_.getAngularVelocity());
  return nu;
}

int HullWorld::seabed_contact_points() const {
  if (!seabed_) return 0;
  int points = 0;
  const int manifolds = dispatcher_.getNumManifolds();
  for (int i = 0; i < manifolds; ++i) {
    const btPersistentManifold* m = dispatcher_.getManifoldByIndexInternal(i);
    const bool ours = (m->getBody0() == &hull_ && m->getBody1() == &*seabed_) ||
                      (m->getBody0() == &*seabed_ && m->getBody1() == &hull_);
    if (!ours) continue;
    for (int j = 0; j < m->getNumContacts(); ++j) {
      if (m->getContactPoint(j).getDistance() <= 0.0) ++points;
    }
  }
  return points;
}

}  // namespace divesim::physics
