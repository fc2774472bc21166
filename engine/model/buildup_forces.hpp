// The force components of the build-up model other than mass, damping matrix and cross-flow
// (component_buildup.hpp assembles them): hull lift and drag, propeller thrust and torque, and the
// lift and induced drag of the rudder and stern planes. All return right-hand-side body wrenches.
#pragma once

#include "model/component_buildup_params.hpp"
#include "model/types.hpp"

namespace divesim::model {

// The hull as a low-aspect-ratio wing in the vertical plane (MSS forceLiftDrag.m and
// coeffLiftDrag.m with sigma = 0): angle of attack alpha = atan2(w_r, u_r), C_L = C_L,alpha alpha with
// Hoerner/Jones' slope pi AR / (1 + sqrt(1 + (AR/2)^2)), AR = D^2 / S, and
// C_D = C_D0 + C_L^2 / (pi e AR); lift and drag act on the speed U_r = |(u_r, v_r, w_r)| and S.
class HullLiftDrag {
 public:
  // zero_lift_cd: C_D0 on the planform area S.
  HullLiftDrag(double span, double planform_area, double zero_lift_cd, double oswald_efficiency, double rho);
  Vec6 wrench(const Vec6& nu_r) const;  // [X, 0, Z, 0, 0, 0]

 private:
  double half_rho_s_, cd0_, cl_alpha_, induced_factor_;
};

// Thrust along x and torque in roll of a propeller at n rpm (saturated) when the vehicle moves at
// speed U over ground: J = V_a / (n D) with V_a = advance_speed_ratio U, K_T and K_Q linear in J
// between (0, kt0) and (j_max, kt_max), i.e. T = rho D^4 (kt0 |n| n + (kt_max - kt0)/j_max (V_a/D) |n|)
// for n > 0 and rho D^4 kt0 |n| n in reverse (K_Q likewise with D^5); the hull feels (1 - t) T.
Vec6 propeller_wrench(const PropellerParams& p, double rho, double rpm, double speed);

// Rudder and stern-plane lift and induced drag (remus100.m): with U_h^2 = u_r^2 + v_r^2 and
// U_v^2 = u_r^2 + w_r^2,
//   Y = -1/2 rho U_h^2 A_r C_L,r delta_r,  N = x_r Y,  X += Y delta_r,
//   Z = -1/2 rho U_v^2 A_s C_L,s delta_s,  M = -x_s Z, X += Z delta_s.
// delta_r here is in MSS's sign (positive turns to starboard); the caller converts DiveSim's.
Vec6 fin_wrench(const ControlSurfaceParams& rudder, const ControlSurfaceParams& stern, double rho,
                const Vec6& nu_r, double delta_r_starboard, double delta_s);

}  // namespace divesim::model
