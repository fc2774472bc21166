// Derivation (continuous time, then what Bullet's tick does with it).
//
// Bullet integrates the WORLD-frame linear velocity v_w and angular velocity w_w of a body with
// scalar mass m and world inertia I_w = R I R^T (I = diag of the body's principal moments). With
// gravity off, damping 0 and the gyroscopic flags cleared, one tick of its semi-implicit Euler is
//     v_w+ = v_w + dt F_w / m,      w_w+ = w_w + dt I_w^-1 tau_w,
//     p+   = p + dt v_w+,           R+   = exp(dt [w_w+]x) R,
// i.e. dv_w/dt = F_w/m and dw_w/dt = I_w^-1 tau_w, with no omega x (I omega) term of its own.
//
// The Fossen model gives the body-frame derivative nu_dot = [v_b_dot; w_b_dot] of the body
// velocities v_b = R^T v_w, w_b = R^T w_w. With R_dot = R [w_b]x:
//   linear:  v_w = R v_b  =>  dv_w/dt = R (v_b_dot + w_b x v_b)
//            so F_w = m R (v_b_dot + w_b x v_b).
//            The w_b x v_b term is transport (frame rotation), not a force; leaving it out would make
//            the body-frame velocity rotate away under any turn.
//   angular: w_w = R w_b  =>  dw_w/dt = R w_b_dot + R [w_b]x w_b = R w_b_dot   (w_b x w_b = 0)
//            so tau_w = I_w R w_b_dot = R I R^T R w_b_dot = R (I w_b_dot).
//            The gyroscopic term w x (I w) is already inside nu_dot (the model's C_RB(nu) nu), so it
//            must NOT be added here and Bullet's own gyroscopic integration must stay off; otherwise
//            it is counted twice (tests/unit/physics/test_free_spin.cpp checks this).
// The added mass never enters Bullet: m and I here are only the carrier that turns the wrench back
// into nu_dot, so any r_G or M_A coupling the model has is reproduced exactly.
//
// In the discrete tick R, v_b and w_b are taken at the start of the tick, the same R from which
// Bullet forms I_w, so the velocity update reproduces nu_dot to first order in dt (Bullet is a
// first-order integrator; the RK4 plant is the higher-order reference).
#include "physics/compensated_wrench.hpp"

namespace divesim::physics {

WorldWrench compensated_wrench(const model::Mat3& body_to_world, const model::Vec6& nu,
                               const model::Vec6& nu_dot, double mass, const model::Vec3& inertia) {
  const model::Vec3 v = nu.head<3>();
  const model::Vec3 w = nu.tail<3>();
  const model::Vec3 v_dot = nu_dot.head<3>();
  const model::Vec3 w_dot = nu_dot.tail<3>();
  WorldWrench out;
  out.force = body_to_world * (mass * (v_dot + w.cross(v)));
  out.torque = body_to_world * inertia.cwiseProduct(w_dot);
  return out;
}

}  // namespace divesim::physics
