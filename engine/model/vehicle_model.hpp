// What a plant needs from a vehicle's force model, whatever the vehicle: the body-frame acceleration
// nu_dot for a state, actuators and water, the mass matrix it was solved with, and the mass and
// inertia of the rigid carrier body Bullet integrates (physics/compensated_wrench.hpp). Implemented
// by the coefficient-table model (Hydrodynamics, INFANTE) and the component build-up model
// (ComponentBuildup, REMUS 100). Pure maths: Eigen and the standard library only.
#pragma once

#include <string_view>

#include "model/types.hpp"

namespace divesim::model {

// The right-hand side split into its physical parts, all body-frame wrenches [N, N m] on the
// right-hand side (sum = generalised force that M must accelerate).
struct WrenchBreakdown {
  Vec6 rigid_coriolis = Vec6::Zero();   // -C_RB nu (or -C_RB nu_r, as the model defines it)
  Vec6 added_coriolis = Vec6::Zero();   // -C_A(nu_r) nu_r (minus its u-linear part in Totals form)
  Vec6 damping = Vec6::Zero();          // lift and drag of the hull: -D(nu_r) nu_r
  Vec6 restoring = Vec6::Zero();        // -g(eta)
  Vec6 control = Vec6::Zero();          // stern plane, rudder, propeller
  Vec6 current_inertia = Vec6::Zero();  // inertia of the moving water (mass times nu_c_dot)
  Vec6 external = Vec6::Zero();         // Flow::external_wrench
  Vec6 total() const {
    return rigid_coriolis + added_coriolis + damping + restoring + control + current_inertia + external;
  }
};

class VehicleModel {
 public:
  virtual ~VehicleModel() = default;

  virtual std::string_view name() const = 0;

  // M = M_RB + M_A about the body origin: symmetric positive definite, the matrix acceleration()
  // solves with (acceleration = M^-1 wrenches().total()).
  virtual const Mat6& mass_matrix() const = 0;

  // The carrier body of the Bullet plant: scalar mass [kg] and principal moments about the body
  // origin [kg m^2], body axes. Any positive values reproduce nu_dot exactly (the compensated wrench
  // divides them out again); the vehicle's own mass and inertia keep Bullet's numbers physical.
  virtual double body_mass() const = 0;
  virtual Vec3 body_inertia() const = 0;

  // Body-frame velocity of the water nu_c for this attitude (what the hull's velocity is relative to).
  virtual Vec6 current_body(const Vec6& eta, const Flow& flow) const = 0;

  virtual WrenchBreakdown wrenches(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                                   const Flow& flow) const = 0;
  // nu_dot, the body-frame acceleration both plants integrate.
  virtual Vec6 acceleration(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                            const Flow& flow) const = 0;

 protected:
  VehicleModel() = default;
  VehicleModel(const VehicleModel&) = default;
  VehicleModel& operator=(const VehicleModel&) = default;
};

}  // namespace divesim::model
