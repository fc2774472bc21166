// Constant description of a torpedo-shaped AUV for the component build-up model (Fossen 2021, ch. 8;
// the structure of MSS remus100.m): the hull by its geometry, the propeller by a linear KT/KQ line in
// the advance ratio, the fins by area, lift slope and position, and the low-speed damping by time
// constants and damping ratios. remus100.hpp gives REMUS 100's values. Signs follow DiveSim
// (types.hpp): the model converts to its sources' conventions internally.
#pragma once

#include <string>

#include "model/types.hpp"

namespace divesim::model {

struct PropellerParams {
  double diameter = 0;             // D_prop [m]
  double thrust_deduction = 0;     // t: the hull feels (1 - t) of the thrust [-]
  double advance_speed_ratio = 1;  // V_a / U = 1 - w (wake fraction w) [-]
  // Open-water curve, linear between J = 0 and J = j_max (forward thrust only; reverse uses kt0/kq0).
  double kt0 = 0, kq0 = 0;        // K_T, K_Q at J = 0 [-]
  double kt_max = 0, kq_max = 0;  // K_T, K_Q at J = j_max [-]
  double j_max = 1;               // advance ratio of the second point [-]
  double roll_torque_factor = 1;  // fraction of the shaft torque felt in roll (calibration) [-]
  double max_rpm = 0;             // |n| saturation [rpm]
  bool operator==(const PropellerParams&) const = default;
};

// A pair of control surfaces acting together (rudder: sway and yaw; stern planes: heave and pitch).
struct ControlSurfaceParams {
  double area = 0;        // total area of the pair [m^2]
  double lift_slope = 0;  // C_L per rad of deflection [-]; induced drag is lift_slope * delta^2
  double x = 0;           // position along body x of the centre of pressure [m] (< 0: aft)
  bool operator==(const ControlSurfaceParams&) const = default;
};

struct ComponentBuildupParams {
  std::string name = "unnamed";

  // Hull: a cylinder-like body of this length and diameter, whose mass and added mass are those of
  // the prolate spheroid with semi-axes a = spheroid_scale L/2, b = spheroid_scale D/2.
  double length = 0;             // L [m]
  double diameter = 0;           // D [m]
  double spheroid_scale = 1;     // [-]
  double planform_fraction = 1;  // planform area S = planform_fraction L D [-]
  Vec3 r_G = Vec3::Zero();       // centre of gravity w.r.t. the body origin (centre of the hull) [m]
  Vec3 r_B = Vec3::Zero();       // centre of buoyancy w.r.t. the body origin [m]

  // Water density per component [kg/m^3]. One value is physical; separate ones let a model follow a
  // source whose routines each carry their own constant.
  double rho = 1026;                  // hull lift and drag, propeller, fins
  double rho_rigid_body = 1026;       // spheroid mass (the vehicle's mass is that of the displaced water)
  double rho_added_mass = 1026;       // Imlay's added mass
  double rho_cross_flow = 1026;       // cross-flow drag strips
  double kinematic_viscosity = 1e-6;  // [m^2/s], for the cross-flow Reynolds number

  double gravity = 9.81;    // g [m/s^2]; W = m g
  double delta_weight = 0;  // W - B [N]

  // Added inertia in roll as a fraction of the spheroid's I_x (Imlay gives none for a body of
  // revolution) [-].
  double roll_added_inertia_ratio = 0;
  // Terms of C_A(nu_r) set to zero: the Munk moments in pitch and yaw and the quadratic velocity
  // terms they pair with (entries (1,5), (1,6), (2,6), (3,5) and their transposes, 1-based), which
  // destabilise the model without quadratic rotational damping.
  bool drop_pitch_yaw_munk = true;

  // Hull lift and drag (a low-aspect-ratio wing of span D and area S).
  double hull_drag_coefficient = 0;  // C_d on the frontal area pi b^2 (zero lift) [-]
  double oswald_efficiency = 1;      // e in C_D = C_D0 + C_L^2 / (pi e AR) [-]
  int cross_flow_strips = 20;        // the strip integral has cross_flow_strips + 1 stations

  // Linear damping, diagonal: D_ii = M_ii / T_i in surge, sway, heave (= sway) and yaw, and
  // M_ii 2 zeta_i omega_i in roll and pitch with omega_i from the metacentric stiffness.
  double surge_time_constant = 1, sway_time_constant = 1, yaw_time_constant = 1;  // [s]
  double roll_damping_ratio = 0, pitch_damping_ratio = 0;                         // [-]
  // The surge term fades with speed: D_11 exp(-surge_fade_rate U_g) [s/m], as form drag takes over.
  double surge_fade_rate = 0;
  // U_g as remus100.m computes it: sqrt(u + v^2) (u to the first power), instead of sqrt(u^2 + v^2).
  bool surge_fade_speed_as_mss = false;

  PropellerParams propeller;
  ControlSurfaceParams rudder, stern;
  double max_fin_angle = 0;  // |delta| saturation for rudder and stern planes [rad]
  bool operator==(const ComponentBuildupParams&) const = default;
};

}  // namespace divesim::model
