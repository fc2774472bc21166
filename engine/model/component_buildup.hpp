// The component build-up model of a torpedo-shaped AUV (Fossen 2021 ch. 8; the structure of MSS
// remus100.m), written in the relative velocity nu_r = nu - nu_c:
//   M nu_r_dot = tau - C(nu_r) nu_r - D(nu) nu_r + tau_liftdrag(nu_r) + tau_crossflow(nu_r) - g(eta),
//   nu_dot = nu_c_dot + nu_r_dot,
// with M = M_RB + M_A (spheroid and Imlay), C = C_RB(omega) + C_A(nu_r) (C_A without the pitch and yaw
// Munk terms), D the diagonal linear damping (surge term fading as exp(-3 U)), the hull as a
// lifting body, strip cross-flow drag, a propeller on a KT/KQ line and lifting fins, W = B.
// Writing the rigid body on nu_r with C_RB independent of the linear velocity is exact for a current
// that is constant and irrotational in the earth frame (Fossen 2021, ch. 10, ocean currents).
//
// Inputs, in DiveSim's conventions (types.hpp): stern > 0 dives, rudder > 0 turns to port
// (converted here to MSS's delta_r = -rudder), propeller_rpm drives the propeller; thrust is
// ignored. Fins saturate at max_fin_angle and the propeller at max_rpm, as in remus100.m.
//
// The current: remus100.m takes a horizontal current of speed V_c towards direction beta_c and a
// vertical w_c, and brings it into the body frame with the yaw angle only,
//   nu_c = [V_c cos(beta_c - psi), V_c sin(beta_c - psi), w_c, 0, 0, 0] = [R_z(psi)^T v_c; 0],
//   nu_c_dot = [r v_c, -r u_c, 0, 0, 0, 0].
// Here v_c = Flow::current_ned = (V_c cos beta_c, V_c sin beta_c, w_c) and nu_c follows the same
// yaw-only rule; Flow::current_accel_ned adds R_z(psi)^T of itself to nu_c_dot, Flow::rotation_body
// is the angular part of nu_c, and Flow::external_wrench is added to the right-hand side.
#pragma once

#include "model/buildup_forces.hpp"
#include "model/component_buildup_params.hpp"
#include "model/cross_flow.hpp"
#include "model/spheroid.hpp"
#include "model/vehicle_model.hpp"

namespace divesim::model {

class ComponentBuildup final : public VehicleModel {
 public:
  // Throws std::invalid_argument for a geometry the model cannot represent (non-positive sizes, a
  // spheroid that is not prolate, CG not below CB, which leaves no roll and pitch stiffness for the
  // damping ratios, or a non-positive time constant).
  explicit ComponentBuildup(const ComponentBuildupParams& params);

  std::string_view name() const override { return params_.name; }
  const ComponentBuildupParams& params() const { return params_; }

  const Mat6& rigid_body_mass() const { return m_rb_; }    // M_RB about the origin
  const Mat6& added_mass() const { return m_a_; }          // M_A (diagonal)
  const Mat6& mass_matrix() const override { return m_; }  // M_RB + M_A
  double body_mass() const override { return body_.mass; }
  Vec3 body_inertia() const override { return m_rb_.diagonal().tail<3>(); }
  double weight() const { return weight_; }
  double buoyancy() const { return weight_ - params_.delta_weight; }

  Mat6 rigid_coriolis_matrix(const Vec3& omega) const;  // C_RB(omega), skew-symmetric
  Mat6 added_coriolis_matrix(const Vec6& nu_r) const;   // C_A(nu_r) with the dropped terms, skew-symmetric
  Vec6 restoring(const Vec6& eta) const;                // g(eta) (left-hand-side sign)
  // Diagonal of D(nu): the linear damping, with the surge term faded by the speed over ground of nu.
  Vec6 linear_damping(const Vec6& nu) const;
  // All dissipative and lifting hull forces on the right-hand side:
  // -D(nu) nu_r + tau_liftdrag(nu_r) + tau_crossflow(nu_r).
  Vec6 hull_forces(const Vec6& nu, const Vec6& nu_r) const;
  // Propeller and fins on the right-hand side (the propeller's advance speed uses the speed of nu).
  Vec6 control(const Vec6& nu, const Vec6& nu_r, const ActuatorState& act) const;

  Vec6 current_body(const Vec6& eta, const Flow& flow) const override;
  // Body-frame derivative of nu_c (see the header comment).
  Vec6 current_rate(const Vec6& eta, const Vec6& nu, const Flow& flow) const;

  // current_inertia = M nu_c_dot, so that acceleration = M^-1 total() = nu_c_dot + nu_r_dot.
  WrenchBreakdown wrenches(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                           const Flow& flow) const override;
  Vec6 acceleration(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                    const Flow& flow) const override;

 private:
  ComponentBuildupParams params_;
  double a_, b_;  // spheroid semi-axes [m]
  SpheroidBody body_;
  Mat6 m_rb_, m_a_, m_;
  Eigen::LDLT<Mat6> m_ldlt_;
  double weight_;
  Vec6 damping_diagonal_;  // D before the surge fading
  HullLiftDrag lift_drag_;
  CrossFlowDrag cross_flow_;
};

}  // namespace divesim::model
