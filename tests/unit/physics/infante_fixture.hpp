// INFANTE for the physics tests, built from docs/model.md §1.2-§1.4 (Set B, totals form, W = B) so
// these tests do not depend on the TOML loader (engine/sim, written in parallel). The numbers are
// those of assets/vehicles/infante.toml; tests/support/infante.hpp loads that file once the loader
// exists.
#pragma once

#include <string>

#include "model/vehicle_params.hpp"

namespace divesim::physics::testing {

inline model::VehicleParams infante_set_b() {
  model::VehicleParams p;
  // Move-assigned: GCC 12 at -O3 flags assigning a literal to a std::string member with a bogus
  // -Wrestrict (GCC bug 105329).
  p.name = std::string("INFANTE (physics test fixture)");
  p.linear_set = std::string("B");
  p.mass = 2234.5;
  p.inertia = model::Vec3(700.0, 1700.0, 2000.0);
  p.r_G = model::Vec3::Zero();
  p.r_B = model::Vec3(0.0, 0.0, -0.041);  // BG B = 897.8 N m/rad
  p.gravity = 9.81;
  p.delta_weight = 0.0;
  p.length = 4.215;
  p.water_density = 1030.0;
  p.coriolis_form = model::CoriolisForm::Totals;
  model::HydroCoefficients& h = p.hydro;
  // Added mass; Z_qdot = M_wdot and Y_rdot = N_vdot symmetrised to their means (§1.3).
  h.X_udot = -141.9;
  h.Y_vdot = -1715.4;
  h.Y_rdot = 571.95;
  h.N_vdot = 571.95;
  h.Z_wdot = -4617.0;
  h.Z_qdot = -1896.2;
  h.M_wdot = -1896.2;
  h.M_qdot = -1692.3;
  h.N_rdot = -1349.0;
  h.K_pdot = -40.6;
  // Surge (X_qq = 0: the table's +9587.4 is a slip, §1.3).
  h.X_uu = -35.4;
  h.X_ww = -89.48;
  h.X_vv = -128.0;
  h.X_qq = 0.0;
  h.X_rr = 832.0;
  h.X_wq = 137.0;
  // Sway and yaw: Set A lateral estimates (§1.4) and the table's cross-flow terms.
  h.Y_uv = -915.0;
  h.Y_ur = 1157.0;
  h.N_uv = -285.0;
  h.N_ur = -2601.0;
  h.Y_vv = -667.5;
  h.Y_rr = -32.5;
  h.N_vv = 433.8;
  h.N_rr = -310.0;
  // Heave and pitch, Set B totals and cross-flow estimates (§1.4).
  h.Z_uw = -6003.0;
  h.Z_uq = -4250.0;
  h.Z_ww = -1200.0;
  h.M_uw = 3857.0;
  h.M_uq = -12607.0;
  h.M_qq = -2800.0;
  // Roll damping estimate (no data in the thesis).
  h.K_p = -490.0;
  h.K_pp = -200.0;
  // Fins.
  h.Z_ds = -689.7;
  h.M_ds = -791.3;
  h.Y_dr = 117.2;
  h.N_dr = -266.0;
  h.X_dsds = -455.0;
  h.X_drdr = -80.3;
  h.X_wds = -221.7;
  h.X_qds = -308.9;
  p.fins.stall_angle = 0.436332313;  // 25 deg
  return p;
}

// The same mass properties with no water at all (no added mass, no hydrodynamic forces, W = B, CB at
// the CG): a free rigid body, for the torque-free tests.
inline model::VehicleParams rigid_body_only() {
  model::VehicleParams p = infante_set_b();
  p.name = std::string("INFANTE rigid body in vacuum");
  p.hydro = model::HydroCoefficients{};
  p.r_B = p.r_G;
  p.delta_weight = 0.0;
  return p;
}

}  // namespace divesim::physics::testing
