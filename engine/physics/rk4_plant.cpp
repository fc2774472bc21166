#include "physics/rk4_plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "model/kinematics.hpp"
#include "physics/plant_diverged.hpp"

namespace divesim::physics {
namespace {

Eigen::Quaterniond unit_quaternion(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
}

}  // namespace

Rk4Plant::Rk4Plant(const model::VehicleParams& params)
    : Rk4Plant(std::make_shared<const model::Hydrodynamics>(params)) {}

Rk4Plant::Rk4Plant(std::shared_ptr<const model::VehicleModel> vehicle) : vehicle_(std::move(vehicle)) {
  if (!vehicle_) throw std::invalid_argument("Rk4Plant: no vehicle model");
}

void Rk4Plant::reset(const model::RigidState& initial) {
  if (!initial.eta.allFinite() || !initial.nu.allFinite()) {
    throw std::invalid_argument("Rk4Plant::reset: initial state is not finite");
  }
  const Eigen::Quaterniond q(model::rotation_zyx(initial.eta(3), initial.eta(4), initial.eta(5)));
  x_.position = initial.eta.head<3>();
  x_.attitude = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  x_.nu = initial.nu;
  last_acceleration_.setZero();
}

Rk4Plant::Point Rk4Plant::derivative(const Point& x, const model::ActuatorState& act,
                                     const model::Flow& flow) const {
  // Intermediate stages are not renormalised (that would break the order); the rotation used for
  // the kinematics and the Euler angles is that of the normalised quaternion.
  const model::Mat3 r = unit_quaternion(x.attitude).toRotationMatrix();
  model::Vec6 eta;
  eta.head<3>() = x.position;
  eta.tail<3>() = model::euler_zyx(r);
  const double w = x.attitude(0), qx = x.attitude(1), qy = x.attitude(2), qz = x.attitude(3);
  const double p = x.nu(3), q = x.nu(4), rr = x.nu(5);
  Point d;
  d.position = r * x.nu.head<3>();
  // q_dot = 1/2 q (x) [0, omega_body]
  d.attitude = 0.5 * Eigen::Vector4d(-qx * p - qy * q - qz * rr, w * p + qy * rr - qz * q,
                                     w * q + qz * p - qx * rr, w * rr + qx * q - qy * p);
  d.nu = vehicle_->acceleration(eta, x.nu, act, flow);
  return d;
}

Rk4Plant::Point Rk4Plant::advance(const Point& x, const Point& slope, double h) {
  Point out;
  out.position = x.position + h * slope.position;
  out.attitude = x.attitude + h * slope.attitude;
  out.nu = x.nu + h * slope.nu;
  return out;
}

void Rk4Plant::step(const model::ActuatorState& act, const model::Flow& flow, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("Rk4Plant::step: dt must be positive and finite, got " + std::to_string(dt));
  }
  const Point k1 = derivative(x_, act, flow);
  const Point k2 = derivative(advance(x_, k1, 0.5 * dt), act, flow);
  const Point k3 = derivative(advance(x_, k2, 0.5 * dt), act, flow);
  const Point k4 = derivative(advance(x_, k3, dt), act, flow);
  Point mean;
  mean.position = (k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position) / 6.0;
  mean.attitude = (k1.attitude + 2.0 * k2.attitude + 2.0 * k3.attitude + k4.attitude) / 6.0;
  mean.nu = (k1.nu + 2.0 * k2.nu + 2.0 * k3.nu + k4.nu) / 6.0;
  Point next = advance(x_, mean, dt);
  next.attitude.normalize();
  if (!next.position.allFinite() || !next.attitude.allFinite() || !next.nu.allFinite()) {
    throw PlantDiverged("Rk4Plant::step: the model returned a non-finite acceleration");
  }
  x_ = next;
  last_acceleration_ = mean.nu;
}

model::RigidState Rk4Plant::state() const {
  model::RigidState s;
  s.eta.head<3>() = x_.position;
  s.eta.tail<3>() = model::euler_zyx(unit_quaternion(x_.attitude).toRotationMatrix());
  s.nu = x_.nu;
  return s;
}

}  // namespace divesim::physics
