#include "model/buildup_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace divesim::model {

HullLiftDrag::HullLiftDrag(double span, double planform_area, double zero_lift_cd, double oswald_efficiency,
                           double rho)
    : half_rho_s_(0.5 * rho * planform_area), cd0_(zero_lift_cd) {
  const double ar = span * span / planform_area;
  cl_alpha_ = std::numbers::pi * ar / (1.0 + std::sqrt(1.0 + 0.25 * ar * ar));
  induced_factor_ = 1.0 / (std::numbers::pi * oswald_efficiency * ar);
}

Vec6 HullLiftDrag::wrench(const Vec6& nu_r) const {
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2);
  const double alpha = std::atan2(w, u);
  const double cl = cl_alpha_ * alpha;
  const double cd = cd0_ + cl * cl * induced_factor_;
  const double q_s = half_rho_s_ * (u * u + v * v + w * w);
  const double drag = q_s * cd, lift = q_s * cl;
  // Drag along -flow, lift normal to it in the x-z plane (both rotated from the flow axes by alpha).
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Vec6 out = Vec6::Zero();
  out(0) = -ca * drag + sa * lift;
  out(2) = -sa * drag - ca * lift;
  return out;
}

Vec6 propeller_wrench(const PropellerParams& p, double rho, double rpm, double speed) {
  const double n = std::clamp(rpm, -p.max_rpm, p.max_rpm) / 60.0;  // [rev/s]
  const double d = p.diameter;
  const double d4 = d * d * d * d;
  double thrust = 0.0, torque = 0.0;
  if (n > 0.0) {
    const double va_over_d = p.advance_speed_ratio * speed / d;
    thrust = rho * d4 * (p.kt0 * n * n + (p.kt_max - p.kt0) / p.j_max * va_over_d * n);
    torque = rho * d4 * d * (p.kq0 * n * n + (p.kq_max - p.kq0) / p.j_max * va_over_d * n);
  } else {
    // Reverse (braking): the J = 0 coefficients, as the linear line holds only for J >= 0.
    thrust = rho * d4 * p.kt0 * std::abs(n) * n;
    torque = rho * d4 * d * p.kq0 * std::abs(n) * n;
  }
  Vec6 out = Vec6::Zero();
  out(0) = (1.0 - p.thrust_deduction) * thrust;
  out(3) = p.roll_torque_factor * torque;
  return out;
}

Vec6 fin_wrench(const ControlSurfaceParams& rudder, const ControlSurfaceParams& stern, double rho,
                const Vec6& nu_r, double delta_r_starboard, double delta_s) {
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2);
  const double y = -0.5 * rho * (u * u + v * v) * rudder.area * rudder.lift_slope * delta_r_starboard;
  const double z = -0.5 * rho * (u * u + w * w) * stern.area * stern.lift_slope * delta_s;
  Vec6 out;
  out << y * delta_r_starboard + z * delta_s,  // induced drag C_L delta^2 of both pairs
      y, z, 0.0,
      -stern.x * z,  // aft of the origin (x < 0) an upward force (z < 0) pitches the nose down
      rudder.x * y;
  return out;
}

}  // namespace divesim::model
