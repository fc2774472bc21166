#include "model/component_buildup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace divesim::model {
namespace {

const ComponentBuildupParams& validated(const ComponentBuildupParams& p) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("component build-up model '" + p.name + "': " + why);
  };
  if (!(p.length > 0.0) || !(p.diameter > 0.0) || !(p.spheroid_scale > 0.0) || !(p.planform_fraction > 0.0)) {
    fail("length, diameter, spheroid_scale and planform_fraction must be positive");
  }
  if (!(p.length > p.diameter)) fail("the hull must be longer than its diameter (a prolate spheroid)");
  if (!(p.r_G.z() > p.r_B.z())) fail("the CG must lie below the CB (z_G > z_B) for roll and pitch stiffness");
  if (!(p.surge_time_constant > 0.0) || !(p.sway_time_constant > 0.0) || !(p.yaw_time_constant > 0.0)) {
    fail("damping time constants must be positive");
  }
  if (!(p.gravity > 0.0) || !(p.propeller.diameter > 0.0) || !(p.propeller.j_max > 0.0)) {
    fail("gravity, propeller diameter and j_max must be positive");
  }
  if (p.cross_flow_strips < 1) fail("cross_flow_strips must be at least 1");
  return p;
}

// Euler rotation about z only: the frame remus100.m brings the current into the body with.
Vec3 yaw_to_body(double psi, const Vec3& v_ned) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * v_ned.x() + s * v_ned.y(), -s * v_ned.x() + c * v_ned.y(), v_ned.z()};
}

}  // namespace

ComponentBuildup::ComponentBuildup(const ComponentBuildupParams& params)
    : params_(validated(params)),
      a_(0.5 * params.spheroid_scale * params.length),
      b_(0.5 * params.spheroid_scale * params.diameter),
      body_(spheroid_body(a_, b_, params.rho_rigid_body)),
      m_rb_(rigid_body_mass_about_origin(body_, params.r_G)),
      m_a_(imlay_added_mass(a_, b_, params.rho_added_mass, params.roll_added_inertia_ratio)),
      m_(m_rb_ + m_a_),
      m_ldlt_(m_),
      weight_(body_.mass * params.gravity),
      lift_drag_(params.diameter, params.planform_fraction * params.length * params.diameter,
                 // C_d on the frontal area pi b^2, restated on the planform area S
                 params.hull_drag_coefficient * std::numbers::pi * b_ * b_ /
                     (params.planform_fraction * params.length * params.diameter),
                 params.oswald_efficiency, params.rho),
      cross_flow_(params.length, params.diameter, params.rho_cross_flow, params.kinematic_viscosity,
                  params.cross_flow_strips) {
  // Dmtrx.m: heave takes the sway time constant; roll and pitch take their damping ratio times the
  // natural frequency of the metacentric spring W (z_G - z_B) on M_44 and M_55.
  const double bg = params.r_G.z() - params.r_B.z();
  const double w4 = std::sqrt(weight_ * bg / m_(3, 3));
  const double w5 = std::sqrt(weight_ * bg / m_(4, 4));
  damping_diagonal_ << m_(0, 0) / params.surge_time_constant, m_(1, 1) / params.sway_time_constant,
      m_(2, 2) / params.sway_time_constant, m_(3, 3) * 2.0 * params.roll_damping_ratio * w4,
      m_(4, 4) * 2.0 * params.pitch_damping_ratio * w5, m_(5, 5) / params.yaw_time_constant;
}

Mat6 ComponentBuildup::rigid_coriolis_matrix(const Vec3& omega) const {
  return rigid_coriolis_about_origin(body_, params_.r_G, omega);
}

Mat6 ComponentBuildup::added_coriolis_matrix(const Vec6& nu_r) const {
  Mat6 c = added_coriolis(m_a_, nu_r);
  if (params_.drop_pitch_yaw_munk) {
    // remus100.m: CA(5,3), CA(5,1), CA(6,1), CA(6,2) and their transposes (1-based) set to zero. Each
    // is a skew pair, so C_A stays skew-symmetric.
    c(4, 2) = c(2, 4) = 0.0;
    c(4, 0) = c(0, 4) = 0.0;
    c(5, 0) = c(0, 5) = 0.0;
    c(5, 1) = c(1, 5) = 0.0;
  }
  return c;
}

Vec6 ComponentBuildup::restoring(const Vec6& eta) const {
  // gRvect.m with the third row of R = Rzyx(phi, theta, psi): (-sin theta, cos theta sin phi,
  // cos theta cos phi).
  const double w = weight_, b = buoyancy();
  const double r31 = -std::sin(eta(4));
  const double r32 = std::cos(eta(4)) * std::sin(eta(3));
  const double r33 = std::cos(eta(4)) * std::cos(eta(3));
  const Vec3 d = w * params_.r_G - b * params_.r_B;  // (x_G W - x_B B, y_G W - y_B B, z_G W - z_B B)
  Vec6 g;
  g << -(w - b) * r31, -(w - b) * r32, -(w - b) * r33,  //
      -d.y() * r33 + d.z() * r32,                       //
      -d.z() * r31 + d.x() * r33,                       //
      -d.x() * r32 + d.y() * r31;
  return g;
}

Vec6 ComponentBuildup::linear_damping(const Vec6& nu) const {
  const double u = nu(0), v = nu(1);
  // remus100.m fades D_11 with U_g = sqrt(u^1 + v^2); the flag reproduces it (clamped at zero, where
  // it would be imaginary), otherwise the speed over ground sqrt(u^2 + v^2).
  const double u_g =
      params_.surge_fade_speed_as_mss ? std::sqrt(std::max(0.0, u + v * v)) : std::sqrt(u * u + v * v);
  Vec6 d = damping_diagonal_;
  d(0) *= std::exp(-params_.surge_fade_rate * u_g);
  return d;
}

Vec6 ComponentBuildup::hull_forces(const Vec6& nu, const Vec6& nu_r) const {
  return -linear_damping(nu).cwiseProduct(nu_r) + lift_drag_.wrench(nu_r) + cross_flow_.wrench(nu_r);
}

Vec6 ComponentBuildup::control(const Vec6& nu, const Vec6& nu_r, const ActuatorState& act) const {
  const double limit = params_.max_fin_angle;
  // DiveSim's rudder > 0 turns to port; the fin model's delta_r > 0 turns to starboard.
  const double delta_r = std::clamp(-act.rudder, -limit, limit);
  const double delta_s = std::clamp(act.stern, -limit, limit);
  const double speed = nu.head<3>().norm();  // remus100.m: the advance speed uses U, not U_r
  return propeller_wrench(params_.propeller, params_.rho, act.propeller_rpm, speed) +
         fin_wrench(params_.rudder, params_.stern, params_.rho, nu_r, delta_r, delta_s);
}

Vec6 ComponentBuildup::current_body(const Vec6& eta, const Flow& flow) const {
  Vec6 nu_c;
  nu_c.head<3>() = yaw_to_body(eta(5), flow.current_ned);
  nu_c.tail<3>() = flow.rotation_body;
  return nu_c;
}

Vec6 ComponentBuildup::current_rate(const Vec6& eta, const Vec6& nu, const Flow& flow) const {
  const Vec3 c = yaw_to_body(eta(5), flow.current_ned);
  const double r = nu(5);
  Vec6 d = Vec6::Zero();
  d.head<3>() = yaw_to_body(eta(5), flow.current_accel_ned);
  d(0) += r * c.y();
  d(1) -= r * c.x();
  return d;
}

WrenchBreakdown ComponentBuildup::wrenches(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                                           const Flow& flow) const {
  const Vec6 nu_r = nu - current_body(eta, flow);
  WrenchBreakdown out;
  out.rigid_coriolis = -rigid_coriolis_matrix(nu.tail<3>()) * nu_r;
  out.added_coriolis = -added_coriolis_matrix(nu_r) * nu_r;
  out.damping = hull_forces(nu, nu_r);
  out.restoring = -restoring(eta);
  out.control = control(nu, nu_r, act);
  out.current_inertia = m_ * current_rate(eta, nu, flow);
  out.external = flow.external_wrench;
  return out;
}

Vec6 ComponentBuildup::acceleration(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                                    const Flow& flow) const {
  return m_ldlt_.solve(wrenches(eta, nu, act, flow).total());
}

}  // namespace divesim::model
