// The full 6-DOF Fossen model of docs/model.md §2.2, pure maths (no Bullet, no GL):
//   (M_RB + M_A) nu_dot = tau(nu_r, delta) - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g(eta)
// with nu_r = nu - nu_c. Every term is exposed on its own so tests can check the invariants.
#pragma once

#include "model/types.hpp"
#include "model/vehicle_params.hpp"

namespace divesim::model {

// The right-hand side split into its physical parts, all body-frame wrenches [N, N m] on the
// right-hand side (sum = generalised force that M must accelerate).
struct WrenchBreakdown {
  Vec6 rigid_coriolis = Vec6::Zero();  // -C_RB(nu) nu
  Vec6 added_coriolis = Vec6::Zero();  // -C_A(nu_r) nu_r (minus its u-linear part in Totals form)
  Vec6 damping = Vec6::Zero();         // lift and drag of the hull: -D(nu_r) nu_r
  Vec6 restoring = Vec6::Zero();       // -g(eta)
  Vec6 control = Vec6::Zero();         // stern plane, rudder, thrust
  Vec6 current_inertia = Vec6::Zero(); // M_A nu_c_dot (added-mass force of an accelerating current)
  Vec6 external = Vec6::Zero();        // Flow::external_wrench
  Vec6 total() const {
    return rigid_coriolis + added_coriolis + damping + restoring + control + current_inertia + external;
  }
};

class Hydrodynamics {
 public:
  explicit Hydrodynamics(const VehicleParams& params);

  const VehicleParams& params() const { return params_; }
  const Mat6& rigid_body_mass() const { return m_rb_; }  // M_RB
  const Mat6& added_mass() const { return m_a_; }        // M_A (symmetric, positive semi-definite)
  const Mat6& mass_matrix() const { return m_; }         // M_RB + M_A

  Mat6 rigid_coriolis_matrix(const Vec6& nu) const;     // C_RB(nu), skew-symmetric
  Mat6 added_coriolis_matrix(const Vec6& nu_r) const;   // full C_A(nu_r), skew-symmetric
  Vec6 restoring(const Vec6& eta) const;                // g(eta) (left-hand-side sign)
  Vec6 damping(const Vec6& nu_r) const;                 // D(nu_r) nu_r (left-hand-side sign)
  Vec6 control(const Vec6& nu_r, const ActuatorState& act) const;  // tau (right-hand side)

  // Body-frame current velocity nu_c (linear part; angular part zero) for this attitude.
  Vec6 current_body(const Vec6& eta, const Flow& flow) const;

  WrenchBreakdown wrenches(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                           const Flow& flow) const;
  // nu_dot = M^-1 * wrenches(...).total(): what the force module and the RK4 reference both use.
  Vec6 acceleration(const Vec6& eta, const Vec6& nu, const ActuatorState& act, const Flow& flow) const;

 private:
  VehicleParams params_;
  Mat6 m_rb_, m_a_, m_;
  Eigen::LDLT<Mat6> m_ldlt_;
};

// Fin lift factor: delta for |delta| <= stall, collapsing smoothly to 0 at 90 degrees beyond it.
double effective_fin_angle(double delta, double stall_angle);

}  // namespace divesim::model
