#include "model/remus100.hpp"

#include <cmath>
#include <numbers>

namespace divesim::model {

double wgs84_gravity(double latitude) {
  const double s2 = std::sin(latitude) * std::sin(latitude);
  return 9.7803253359 * (1.0 + 0.001931850400 * s2) / std::sqrt(1.0 - 0.006694384442 * s2);
}

ComponentBuildupParams remus100_params() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  ComponentBuildupParams p;
  p.name = "remus100";

  // Hull (remus100.m): length, diameter, and the spheroid scaled by 1.0096 so that m = 31.9 kg.
  p.length = 1.6;
  p.diameter = 0.19;
  p.spheroid_scale = 1.0096;
  p.planform_fraction = 0.7;     // remus100.m: S = 70 % of L D
  p.r_G = Vec3(0.0, 0.0, 0.02);  // remus100.m: r_bG, CG 2 cm below the CO
  p.r_B = Vec3::Zero();          // remus100.m: r_bB

  // Densities as each MSS routine has them.
  p.rho = 1026;                  // remus100.m (propeller, fins) and forceLiftDrag.m
  p.rho_rigid_body = 1025;       // spheroid.m
  p.rho_added_mass = 1026;       // imlay61.m
  p.rho_cross_flow = 1025;       // crossFlowDrag.m
  p.kinematic_viscosity = 1e-6;  // cylinderDrag.m: Re = U L 1e6

  p.gravity = wgs84_gravity(63.446827 * kDeg);  // remus100.m: latitude of Trondheim, gravity.m
  p.delta_weight = 0.0;                         // remus100.m: B = W

  p.roll_added_inertia_ratio = 0.3;  // remus100.m: r44, A_44 = 0.3 I_x
  p.drop_pitch_yaw_munk = true;      // remus100.m: CA(5,3) = CA(5,1) = CA(6,1) = CA(6,2) = 0

  p.hull_drag_coefficient = 0.42;  // remus100.m: Cd from Allen et al. (2000)
  p.oswald_efficiency = 0.3;       // coeffLiftDrag.m: e
  p.cross_flow_strips = 20;        // crossFlowDrag.m: dx = L/20

  // Linear damping (remus100.m, passed to Dmtrx.m).
  p.surge_time_constant = 20;        // T1
  p.sway_time_constant = 20;         // T2 (Dmtrx.m: T3 = T2 for heave)
  p.yaw_time_constant = 1;           // T6
  p.roll_damping_ratio = 0.3;        // zeta4
  p.pitch_damping_ratio = 0.8;       // zeta5
  p.surge_fade_rate = 3;             // remus100.m: D(1,1) exp(-3 U_g)
  p.surge_fade_speed_as_mss = true;  // remus100.m: U_g = sqrt(nu(1)^1 + nu(2)^2)

  // Propeller (remus100.m, after Allen et al. 2000; Wageningen B-series, 3 blades, BAR 0.718).
  p.propeller.diameter = 0.14;              // D_prop, 5.5 in
  p.propeller.thrust_deduction = 0.1;       // t_prop
  p.propeller.advance_speed_ratio = 0.944;  // Va = 0.944 U
  p.propeller.kt0 = 0.4566;                 // KT_0
  p.propeller.kq0 = 0.0700;                 // KQ_0
  p.propeller.kt_max = 0.1798;              // KT_max at Ja_max
  p.propeller.kq_max = 0.0312;              // KQ_max at Ja_max
  p.propeller.j_max = 0.6632;               // Ja_max = 0.944 * 2.5 / (0.14 * 1525/60)
  p.propeller.roll_torque_factor = 0.1;     // remus100.m: tau(4) = K_prop / 10
  p.propeller.max_rpm = 1525;               // n_max

  // Fins (remus100.m): one fin area S_fin = 0.00665 m^2, two fins per pair, at x = -a (the tail).
  const double fin_area = 0.00665;
  const double tail_x = -0.5 * p.spheroid_scale * p.length;
  p.rudder = {2.0 * fin_area, 0.5, tail_x};  // A_r, CL_delta_r, x_r
  p.stern = {2.0 * fin_area, 0.7, tail_x};   // A_s, CL_delta_s, x_s
  p.max_fin_angle = 20.0 * kDeg;             // delta_max
  return p;
}

}  // namespace divesim::model
