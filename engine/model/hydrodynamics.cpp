#include "model/hydrodynamics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/kinematics.hpp"

namespace divesim::model {
namespace {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return s;
}

Mat6 build_rigid_body_mass(const VehicleParams& p) {
  // Fossen 2021 eq. 3.44 about the body origin; the inertia is given about the CG, so the parallel-axis
  // term -m S(r_G)^2 moves it to the origin (zero for INFANTE, whose origin is the CG).
  const Mat3 s_rg = skew(p.r_G);
  const Mat3 i_o = Mat3(p.inertia.asDiagonal()) - p.mass * s_rg * s_rg;
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = p.mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -p.mass * s_rg;
  m.bottomLeftCorner<3, 3>() = p.mass * s_rg;
  m.bottomRightCorner<3, 3>() = i_o;
  return m;
}

Mat6 build_added_mass(const HydroCoefficients& h) {
  Mat6 a = Mat6::Zero();
  a(0, 0) = -h.X_udot;
  a(1, 1) = -h.Y_vdot;
  a(1, 5) = -h.Y_rdot;
  a(5, 1) = -h.N_vdot;
  a(2, 2) = -h.Z_wdot;
  a(2, 4) = -h.Z_qdot;
  a(4, 2) = -h.M_wdot;
  a(3, 3) = -h.K_pdot;
  a(4, 4) = -h.M_qdot;
  a(5, 5) = -h.N_rdot;
  // An ideal fluid gives a symmetric M_A (docs/model.md §1.3); M = M^T is what makes the kinetic
  // energy a quadratic form and acceleration()'s LDLT solve valid.
  if (h.Y_rdot != h.N_vdot || h.Z_qdot != h.M_wdot) {
    throw std::invalid_argument(
        "added mass: the cross terms must be symmetric (Y_rdot = N_vdot and Z_qdot = "
        "M_wdot, docs/model.md §1.3), got Y_rdot " +
        std::to_string(h.Y_rdot) + ", N_vdot " + std::to_string(h.N_vdot) + ", Z_qdot " +
        std::to_string(h.Z_qdot) + ", M_wdot " + std::to_string(h.M_wdot));
  }
  return a;
}

// The part of -C_A(nu_r) nu_r that is linear in u_r (forward speed times one other velocity). The
// totals Z_uq, M_uw, M_uq, Y_ur, N_uv, N_ur already contain it (the Munk moment among them), so the
// Totals form removes it and the FullAddedMass form removes it from the lift coefficients instead.
// Derivation: with a = M_A nu_r, -C_A nu_r = -[w x a1; v x a1 + w x a2] (w: angular, v: linear);
// keeping the terms u*(v, w, q, r) only (docs/model.md §2.2).
Vec6 added_coriolis_u_linear(const Mat6& ma, const Vec6& nu_r) {
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2), q = nu_r(4), r = nu_r(5);
  const double m11 = ma(0, 0), m22 = ma(1, 1), m33 = ma(2, 2), m26 = ma(1, 5), m35 = ma(2, 4);
  Vec6 out = Vec6::Zero();
  out(1) = -m11 * u * r;
  out(2) = m11 * u * q;
  out(4) = -(m11 - m33) * u * w + m35 * u * q;
  out(5) = -(m22 - m11) * u * v - m26 * u * r;
  return out;
}

}  // namespace

double effective_fin_angle(double delta, double stall_angle) {
  const double mag = std::abs(delta);
  if (mag <= stall_angle) return delta;
  const double half_pi = 0.5 * std::numbers::pi;
  if (mag >= half_pi) return 0.0;
  // Past stall the lift falls along a half cosine from its stall value to zero at 90 degrees:
  // continuous, bounded, and monotone, which is what a controller that overdrives a fin sees.
  const double x = (mag - stall_angle) / (half_pi - stall_angle);
  return std::copysign(stall_angle * 0.5 * (1.0 + std::cos(std::numbers::pi * x)), delta);
}

Hydrodynamics::Hydrodynamics(const VehicleParams& params)
    : params_(params),
      m_rb_(build_rigid_body_mass(params)),
      m_a_(build_added_mass(params.hydro)),
      m_(m_rb_ + m_a_),
      m_ldlt_(m_) {}

Mat6 Hydrodynamics::rigid_coriolis_matrix(const Vec6& nu) const {
  // Fossen 2021 eq. 3.60, the parametrisation independent of linear velocity; skew-symmetric.
  const Vec3 w = nu.tail<3>();
  const Mat3 s_rg = skew(params_.r_G);
  const Mat3 i_o = m_rb_.bottomRightCorner<3, 3>();
  const double m = params_.mass;
  Mat6 c = Mat6::Zero();
  c.topLeftCorner<3, 3>() = m * skew(w);
  c.topRightCorner<3, 3>() = -m * skew(w) * s_rg;
  c.bottomLeftCorner<3, 3>() = m * s_rg * skew(w);
  c.bottomRightCorner<3, 3>() = -skew(i_o * w);
  return c;
}

Mat6 Hydrodynamics::added_coriolis_matrix(const Vec6& nu_r) const {
  // Fossen 2021 eq. 6.43: C_A = [0, -S(a1); -S(a1), -S(a2)], [a1; a2] = M_A nu_r.
  const Vec6 a = m_a_ * nu_r;
  Mat6 c = Mat6::Zero();
  c.topRightCorner<3, 3>() = -skew(a.head<3>());
  c.bottomLeftCorner<3, 3>() = -skew(a.head<3>());
  c.bottomRightCorner<3, 3>() = -skew(a.tail<3>());
  return c;
}

Vec6 Hydrodynamics::restoring(const Vec6& eta) const {
  // Fossen 2021 eq. 4.6, left-hand-side sign.
  const double w = params_.weight(), b = params_.buoyancy();
  const double sf = std::sin(eta(3)), cf = std::cos(eta(3));
  const double st = std::sin(eta(4)), ct = std::cos(eta(4));
  const Vec3 wg = w * params_.r_G, bb = b * params_.r_B;
  const Vec3 d = wg - bb;  // (x_G W - x_B B, y_G W - y_B B, z_G W - z_B B)
  Vec6 g;
  g << (w - b) * st,                       //
      -(w - b) * ct * sf,                  //
      -(w - b) * ct * cf,                  //
      -d.y() * ct * cf + d.z() * ct * sf,  //
      d.z() * st + d.x() * ct * cf,        //
      -d.x() * ct * sf - d.y() * st;
  return g;
}

Vec6 Hydrodynamics::damping(const Vec6& nu_r) const {
  // Hull lift and drag (Healey & Lienard / Silvestre form), returned with the left-hand-side sign:
  // the generalised force on the vehicle is -damping(nu_r).
  const HydroCoefficients& h = params_.hydro;
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2), p = nu_r(3), q = nu_r(4), r = nu_r(5);
  double z_uq = h.Z_uq, m_uw = h.M_uw, m_uq = h.M_uq, y_ur = h.Y_ur, n_uv = h.N_uv, n_ur = h.N_ur;
  if (params_.coriolis_form == CoriolisForm::FullAddedMass) {
    // Viscous-only parts: total minus what C_A contributes (the coefficients of added_coriolis_u_linear).
    const Mat6& a = m_a_;
    z_uq -= a(0, 0);
    m_uw -= -(a(0, 0) - a(2, 2));
    m_uq -= a(2, 4);
    y_ur -= -a(0, 0);
    n_uv -= -(a(1, 1) - a(0, 0));
    n_ur -= -a(1, 5);
  }
  Vec6 f;
  f(0) = h.X_uu * u * std::abs(u) + h.X_vv * v * v + h.X_ww * w * w + h.X_qq * q * q + h.X_rr * r * r +
         h.X_wq * w * q;
  f(1) = h.Y_uv * u * v + y_ur * u * r + h.Y_vv * v * std::abs(v) + h.Y_rr * r * std::abs(r);
  f(2) = h.Z_uw * u * w + z_uq * u * q + h.Z_ww * w * std::abs(w);
  f(3) = h.K_p * p + h.K_pp * p * std::abs(p);
  f(4) = m_uw * u * w + m_uq * u * q + h.M_qq * q * std::abs(q);
  f(5) = n_uv * u * v + n_ur * u * r + h.N_vv * v * std::abs(v) + h.N_rr * r * std::abs(r);
  return -f;
}

Vec6 Hydrodynamics::control(const Vec6& nu_r, const ActuatorState& act) const {
  const HydroCoefficients& h = params_.hydro;
  const double u = nu_r(0), w = nu_r(2), q = nu_r(4);
  const double ds = effective_fin_angle(act.stern, params_.fins.stall_angle);
  const double dr = effective_fin_angle(act.rudder, params_.fins.stall_angle);
  // Lift goes with u|u| so a fin reverses its force when the flow reverses; drag with u^2 sin^2(delta),
  // which is u^2 delta^2 at small angles and stays bounded (flat plate) past stall.
  const double uu = u * std::abs(u);
  const double s_ds = std::sin(act.stern), s_dr = std::sin(act.rudder);
  Vec6 tau;
  tau(0) = act.thrust + h.X_dsds * u * u * s_ds * s_ds + h.X_drdr * u * u * s_dr * s_dr +
           h.X_wds * u * w * ds + h.X_qds * u * q * ds;
  tau(1) = h.Y_dr * uu * dr;
  tau(2) = h.Z_ds * uu * ds;
  tau(3) = 0.0;
  tau(4) = h.M_ds * uu * ds;
  tau(5) = h.N_dr * uu * dr;
  return tau;
}

Vec6 Hydrodynamics::current_body(const Vec6& eta, const Flow& flow) const {
  Vec6 nu_c;
  nu_c.head<3>() = rotation_zyx(eta(3), eta(4), eta(5)).transpose() * flow.current_ned;
  nu_c.tail<3>() = flow.rotation_body;
  return nu_c;
}

WrenchBreakdown Hydrodynamics::wrenches(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                                        const Flow& flow) const {
  const Vec6 nu_c = current_body(eta, flow);
  const Vec6 nu_r = nu - nu_c;
  WrenchBreakdown out;
  out.rigid_coriolis = -rigid_coriolis_matrix(nu) * nu;
  out.added_coriolis = -added_coriolis_matrix(nu_r) * nu_r;
  if (params_.coriolis_form == CoriolisForm::Totals)
    out.added_coriolis -= added_coriolis_u_linear(m_a_, nu_r);
  out.damping = -damping(nu_r);
  out.restoring = -restoring(eta);
  out.control = control(nu_r, act);
  // M_RB nu_dot + M_A nu_r_dot: the added mass reacts to the relative acceleration, so an accelerating
  // current pushes the hull with M_A nu_c_dot. nu_c_dot = R^T vdot_c - omega x nu_c (body frame turns).
  if (flow.current_accel_ned.squaredNorm() > 0.0 || nu_c.head<3>().squaredNorm() > 0.0) {
    Vec6 nu_c_dot = Vec6::Zero();
    nu_c_dot.head<3>() = rotation_zyx(eta(3), eta(4), eta(5)).transpose() * flow.current_accel_ned -
                         nu.tail<3>().cross(nu_c.head<3>());
    out.current_inertia = m_a_ * nu_c_dot;
  }
  out.external = flow.external_wrench;
  return out;
}

Vec6 Hydrodynamics::acceleration(const Vec6& eta, const Vec6& nu, const ActuatorState& act,
                                 const Flow& flow) const {
  return m_ldlt_.solve(wrenches(eta, nu, act, flow).total());
}

}  // namespace divesim::model
