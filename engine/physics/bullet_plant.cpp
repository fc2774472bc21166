#include "physics/bullet_plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "physics/bullet_convert.hpp"
#include "physics/compensated_wrench.hpp"
#include "physics/hull_world.hpp"
#include "physics/plant_diverged.hpp"

namespace divesim::physics {

struct BulletPlant::Impl {
  Impl(std::shared_ptr<const model::VehicleModel> model, const PlantOptions& options)
      : vehicle(checked(std::move(model))), world(vehicle->body_mass(), vehicle->body_inertia(), options) {}

  static std::shared_ptr<const model::VehicleModel> checked(
      std::shared_ptr<const model::VehicleModel> model) {
    if (!model) throw std::invalid_argument("BulletPlant: no vehicle model");
    return model;
  }

  std::shared_ptr<const model::VehicleModel> vehicle;
  HullWorld world;
  // Inputs held over the tick, read by the callback.
  model::ActuatorState act;
  model::Flow flow;
  // The hull's state as of the end of the last tick (or reset): the force module's input for the
  // next tick and what state() returns, extracted from Bullet once per tick.
  model::RigidState current;
  std::uint64_t ticks = 0;
  bool wrench_finite = true;
  model::Vec6 last_acceleration = model::Vec6::Zero();

  // The force module: runs inside stepSimulation before Bullet integrates the tick.
  static void pre_tick(btDynamicsWorld* w, btScalar /*dt*/) {
    auto* self = static_cast<Impl*>(w->getWorldUserInfo());
    btRigidBody& hull = self->world.hull();
    // stepSimulation clears forces only after all its substeps; start every tick from zero.
    hull.clearForces();
    const model::RigidState& s = self->current;  // nothing moves the hull between ticks
    const model::Vec6 nu_dot = self->vehicle->acceleration(s.eta, s.nu, self->act, self->flow);
    const WorldWrench wrench = compensated_wrench(self->world.body_to_world(), s.nu, nu_dot,
                                                  self->world.mass(), self->world.inertia());
    ++self->ticks;
    if (!wrench.force.allFinite() || !wrench.torque.allFinite()) {
      // A NaN in Bullet's broadphase corrupts the world; integrate this tick force-free instead and
      // let step() report it.
      self->wrench_finite = false;
      return;
    }
    hull.applyCentralForce(bt_vector(wrench.force));
    hull.applyTorque(bt_vector(wrench.torque));
  }
};

BulletPlant::BulletPlant(const model::VehicleParams& params, const PlantOptions& options)
    : BulletPlant(std::make_shared<const model::Hydrodynamics>(params), options) {}

BulletPlant::BulletPlant(std::shared_ptr<const model::VehicleModel> vehicle, const PlantOptions& options)
    : impl_(std::make_unique<Impl>(std::move(vehicle), options)) {
  impl_->world.world().setInternalTickCallback(&Impl::pre_tick, impl_.get(), /*isPreTick=*/true);
  reset(model::RigidState{});
}

BulletPlant::~BulletPlant() = default;

void BulletPlant::reset(const model::RigidState& initial) {
  if (!initial.eta.allFinite() || !initial.nu.allFinite()) {
    throw std::invalid_argument("BulletPlant::reset: initial state is not finite");
  }
  impl_->world.set_state(initial);
  impl_->current = impl_->world.state();
  impl_->ticks = 0;
  impl_->wrench_finite = true;
  impl_->last_acceleration.setZero();
}

void BulletPlant::step(const model::ActuatorState& act, const model::Flow& flow, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("BulletPlant::step: dt must be positive and finite, got " +
                                std::to_string(dt));
  }
  impl_->act = act;
  impl_->flow = flow;
  const int ticks = impl_->world.world().stepSimulation(dt, 0);
  if (ticks != 1) {
    throw std::logic_error("Bullet ran " + std::to_string(ticks) + " internal ticks for one step of dt = " +
                           std::to_string(dt) + " s; expected exactly 1");
  }
  if (!impl_->wrench_finite) {
    // Undo the force-free tick so the caller sees the last state the model could evaluate.
    impl_->world.set_state(impl_->current);
    impl_->wrench_finite = true;
    --impl_->ticks;
    throw PlantDiverged("BulletPlant::step: the force module returned a non-finite wrench after " +
                        std::to_string(impl_->ticks) + " ticks");
  }
  const model::Vec6 nu_start = impl_->current.nu;
  impl_->current = impl_->world.state();
  impl_->last_acceleration = (impl_->current.nu - nu_start) / dt;
}

model::RigidState BulletPlant::state() const {
  return impl_->current;
}

model::Vec6 BulletPlant::last_acceleration() const {
  return impl_->last_acceleration;
}

BulletDiagnostics BulletPlant::diagnostics() const {
  const btRigidBody& hull = impl_->world.hull();
  BulletDiagnostics d;
  d.double_precision = btIsDoublePrecision() && sizeof(btScalar) == sizeof(double);
  d.bullet_version = btGetVersion();
  d.ticks = impl_->ticks;
  d.gyroscopic_term =
      (hull.getFlags() & (BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                          BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY)) != 0;
  d.can_sleep = hull.getActivationState() != DISABLE_DEACTIVATION;
  d.linear_damping = hull.getLinearDamping();
  d.angular_damping = hull.getAngularDamping();
  d.gravity = eigen_vector(impl_->world.world().getGravity());
  d.seabed_contact_points = impl_->world.seabed_contact_points();
  d.broadphase_pairs =
      impl_->world.world().getBroadphase()->getOverlappingPairCache()->getNumOverlappingPairs();
  return d;
}

}  // namespace divesim::physics
