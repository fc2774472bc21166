// LeanDynamicsWorld skips Bullet passes that cannot change anything for the hull (the damping and
// interpolation pass, predictive contacts, the collision pass far from the seabed, the island and
// solver passes with nothing to solve). The hull must then move bit for bit as in a stock
// btDiscreteDynamicsWorld holding the same bodies, mid-water and on the seabed.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <random>

#include "physics/hull_world.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing {
namespace {

constexpr double kLeanDt = 0.005;

// Bit-for-bit equality (-0.0 differs from +0.0, which == would not see).
bool same_bits(const btVector3& a, const btVector3& b) {
  return std::memcmp(a.m_floats, b.m_floats, 3 * sizeof(btScalar)) == 0;
}
bool same_bits(const btTransform& a, const btTransform& b) {
  for (int r = 0; r < 3; ++r)
    if (!same_bits(a.getBasis()[r], b.getBasis()[r])) return false;
  return same_bits(a.getOrigin(), b.getOrigin());
}

// A stock Bullet world with a copy of the hull (same construction, flags and state) and, when the
// lean world has one, the same seabed.
class StockWorld {
 public:
  StockWorld(const HullWorld& lean, const PlantOptions& options)
      : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_) {
    const btRigidBody& hull = lean.hull();
    btRigidBody::btRigidBodyConstructionInfo info(hull.getMass(), nullptr,
                                                  const_cast<btCollisionShape*>(hull.getCollisionShape()),
                                                  hull.getLocalInertia());
    info.m_linearDamping = hull.getLinearDamping();
    info.m_angularDamping = hull.getAngularDamping();
    info.m_additionalDamping = false;
    info.m_friction = hull.getFriction();
    info.m_restitution = hull.getRestitution();
    hull_.emplace(info);
    world_.setGravity(btVector3(0, 0, 0));
    hull_->setFlags(hull.getFlags());
    hull_->setCcdMotionThreshold(0.0);
    world_.getDispatchInfo().m_useContinuous = false;
    hull_->setActivationState(DISABLE_DEACTIVATION);
    hull_->setSleepingThresholds(0.0, 0.0);
    world_.addRigidBody(&*hull_);
    if (options.seabed) {
      seabed_shape_.emplace(options.seabed_depth, 0.5);
      btRigidBody::btRigidBodyConstructionInfo bed(0.0, nullptr, &*seabed_shape_);
      bed.m_friction = options.seabed_friction;
      bed.m_restitution = options.seabed_restitution;
      seabed_.emplace(bed);
      world_.addRigidBody(&*seabed_);
    }
    hull_->setCenterOfMassTransform(hull.getCenterOfMassTransform());
    hull_->setLinearVelocity(hull.getLinearVelocity());
    hull_->setAngularVelocity(hull.getAngularVelocity());
  }
  ~StockWorld() {
    if (seabed_) world_.removeRigidBody(&*seabed_);
    world_.removeRigidBody(&*hull_);
  }
  btRigidBody& hull() { return *hull_; }
  btDiscreteDynamicsWorld& world() { return world_; }
  int manifolds() { return dispatcher_.getNumManifolds(); }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  std::optional<btRigidBody> hull_;
  std::optional<SeabedShape> seabed_shape_;
  std::optional<btRigidBody> seabed_;
};

struct Wrench {
  btVector3 force, torque;
};

struct Counts {
  int ticks_with_contacts = 0;
  int ticks_without = 0;
};

// Steps both worlds with the same wrench each tick and fails at the first tick whose hull pose or
// velocity differs in any bit.
template <class WrenchOfTick>
Counts step_both(HullWorld& lean, StockWorld& stock, int ticks, WrenchOfTick wrench_of_tick) {
  Counts counts;
  for (int tick = 0; tick < ticks; ++tick) {
    const Wrench w = wrench_of_tick(tick);
    for (btRigidBody* hull : {&lean.hull(), &stock.hull()}) {
      hull->applyCentralForce(w.force);
      hull->applyTorque(w.torque);
    }
    lean.world().stepSimulation(kLeanDt, 0);
    stock.world().stepSimulation(kLeanDt, 0);
    EXPECT_TRUE(same_bits(lean.hull().getWorldTransform(), stock.hull().getWorldTransform()))
        << "tick " << tick;
    EXPECT_TRUE(same_bits(lean.hull().getLinearVelocity(), stock.hull().getLinearVelocity()))
        << "tick " << tick;
    EXPECT_TRUE(same_bits(lean.hull().getAngularVelocity(), stock.hull().getAngularVelocity()))
        << "tick " << tick;
    if (::testing::Test::HasFailure()) break;
    ++(stock.manifolds() > 0 && lean.seabed_contact_points() > 0 ? counts.ticks_with_contacts
                                                                 : counts.ticks_without);
  }
  return counts;
}

TEST(LeanDynamicsWorld, MidWaterTheHullMovesBitForBitAsInAStockWorld) {
  const model::VehicleParams p = divesim::testing::infante();
  PlantOptions options;
  options.seabed = false;
  HullWorld lean(p.mass, p.inertia, options);
  model::RigidState s0;
  s0.eta(2) = 20.0;
  s0.eta(4) = 0.1;
  s0.nu(0) = 1.2;
  s0.nu(1) = -0.0;  // stays -0 with no force along it, unless the solver's zero delta is added
  s0.nu(5) = -0.0;
  lean.set_state(s0);
  StockWorld stock(lean, options);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  step_both(lean, stock, 3000, [&](int tick) {
    // Ticks without any wrench, ticks with a force along one axis only, and full random wrenches.
    if (tick % 7 == 0) return Wrench{btVector3(0, 0, 0), btVector3(0, 0, 0)};
    if (tick % 5 == 0) return Wrench{btVector3(300 * n(rng), 0, 0), btVector3(0, 80 * n(rng), 0)};
    return Wrench{btVector3(300 * n(rng), 200 * n(rng), 200 * n(rng)),
                  btVector3(40 * n(rng), 80 * n(rng), 40 * n(rng))};
  });
}

TEST(LeanDynamicsWorld, LandingOnTheSeabedTheHullMovesBitForBitAsInAStockWorld) {
  // Sinking from 20 m above the bottom, landing and bouncing: ticks far from it (every pass
  // skipped) and ticks in contact (Bullet's collision, island and solver passes).
  const model::VehicleParams p = divesim::testing::infante();
  PlantOptions options;
  options.seabed_depth = 30.0;
  HullWorld lean(p.mass, p.inertia, options);
  model::RigidState s0;
  s0.eta(2) = 10.0;
  s0.eta(4) = 0.2;
  s0.nu(0) = 1.0;
  s0.nu(2) = 2.0;
  lean.set_state(s0);
  StockWorld stock(lean, options);
  const Counts counts = step_both(lean, stock, 4000, [](int tick) {
    return Wrench{btVector3(0, 0, 2000.0), btVector3(0, tick % 2 ? 50.0 : -50.0, 0)};
  });
  EXPECT_GT(counts.ticks_with_contacts, 100) << "the hull must reach the bottom";
  EXPECT_GT(counts.ticks_without, 100) << "and spend ticks far from it";
}

}  // namespace
}  // namespace divesim::physics::testing
