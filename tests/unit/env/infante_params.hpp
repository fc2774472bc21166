// INFANTE parameters for the env tests, typed in from docs/model.md §1.2-1.4 (Set B) so these tests
// do not depend on the vehicle-file loader.
#pragma once

#include "model/vehicle_params.hpp"

namespace divesim::env::testing {

inline model::VehicleParams infante_params() {
  model::VehicleParams v;
  v.mass = 2234.5;
  v.inertia = {700.0, 1700.0, 2000.0};
  v.r_B = {0.0, 0.0, -0.041};
  v.gravity = 9.81;
  v.length = 4.215;
  v.water_density = 1030.0;
  auto& h = v.hydro;
  h.X_udot = -141.9;
  h.Y_vdot = -1715.4;
  h.Y_rdot = 571.95;
  h.Z_wdot = -4617.0;
  h.Z_qdot = -1896.2;
  h.M_wdot = -1896.2;
  h.M_qdot = -1692.3;
  h.N_vdot = 571.95;
  h.N_rdot = -1349.0;
  h.K_pdot = -40.6;
  h.X_uu = -35.4;
  h.X_ww = -89.48;
  h.X_vv = -128.0;
  h.X_rr = 832.0;
  h.X_wq = 137.0;
  h.Y_uv = -915.0;
  h.Y_ur = 1157.0;
  h.N_uv = -285.0;
  h.N_ur = -2601.0;
  h.Y_vv = -667.5;
  h.Y_rr = -32.5;
  h.N_vv = 433.8;
  h.N_rr = -310.0;
  h.Z_uw = -6003.0;
  h.Z_uq = -4250.0;
  h.Z_ww = -1200.0;
  h.M_uw = 3857.0;
  h.M_uq = -12607.0;
  h.M_qq = -2800.0;
  h.Z_ds = -689.7;
  h.M_ds = -791.3;
  h.Y_dr = 117.2;
  h.N_dr = -266.0;
  h.X_dsds = -455.0;
  h.X_drdr = -80.3;
  h.X_wds = -221.7;
  h.X_qds = -308.9;
  return v;
}

}  // namespace divesim::env::testing
