// The full 6-DOF Fossen model of docs/model.md §2.2, pure maths (no Bullet, no GL):
//   (M_RB + M_A) nu_dot = tau(nu_r, delta) - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g(eta)
// with nu_r = nu - nu_c. Every term is exposed on its own so tests can check the invariants.
#pragma once

#include <string_view>

#include "model/types.hpp"
#include "model/vehicle_model.hpp"
#include "model/vehicle_params.hpp"

namespace divesim::model {

// The coefficient-table model (INFANTE): one VehicleModel.
class Hydrodynamics final : public VehicleModel {
 public:
  // Throws std::invalid_argument when the added-mass cross terms are not symmetric (Y_rdot != N_vdot
  // or Z_qdot != M_wdot): the vehicle file refuses such a table with the key named.
  explicit Hydrodynamics(const VehicleParams& params);

  std::string_view name() const override { return params_.name; }
  const VehicleParams& params() const { return params_; }
  const Mat6& rigid_body_mass() const { return m_rb_; }    // M_RB
  const Mat6& added_mass() const { return m_a_; }          // M_A (symmetric, positive semi-definite)
  const Mat6& mass_matrix() const override { return m_; }  // M_RB + M_A
  // The Bullet carrier gets the table's mass and principal moments about the CG.
  double body_mass() const override { return params_.mass; }
  Vec3 body_inertia() const override { return params_.inertia; }

  Mat6 rigid_coriolis_matrix(const Vec6& nu) const;                // C_RB(nu), skew-symmetric
  Mat6 added_coriolis_matrix(const Vec6& nu_r) const;              // full C_A(nu_r), skew-symmetric
  Vec6 restoring(const Vec6& eta) const;                           // g(eta) (left-hand-side sign)
  Vec6 damping(const Vec6& nu_r) const;                            // D(nu_r) nu_r (left-hand-side sign)
  Vec6 control(const Vec6& nu_r, const ActuatorState& act) const;  // tau (right-hand side)

  // Body-frame current velocity nu_c (linear part; angular part zero) for this attitude.
  Vec6 current_body(const Vec6& eta, const Flow& flow) const override;

  WrenchBreakdown wrenches(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                           const Flow& flow) const override;
  // nu_dot = M^-1 * wrenches(...).total(): what the force module and the RK4 reference both use.
  Vec6 acceleration(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                    const Flow& flow) const override;

 private:
  VehicleParams params_;
  Mat6 m_rb_, m_a_, m_;
  Eigen::LDLT<Mat6> m_ldlt_;
};

// Fin lift factor: delta for |delta| <= stall, collapsing smoothly to 0 at 90 degrees beyond it.
double effective_fin_angle(double delta, double stall_angle);

}  // namespace divesim::model
