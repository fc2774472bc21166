// Constant vehicle description: mass properties, hydrostatics and the dimensional hydrodynamic
// coefficients (SNAME names; each multiplies the product of motion variables in its name, e.g.
// Z_uw * u * w, M_ds * u|u| * delta_s). Loaded from assets/vehicles/*.toml by sim::load_vehicle;
// never changes while stepping (the model/state split of design.md §4).
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "model/types.hpp"

namespace divesim::model {

// How the added-mass Coriolis matrix and the linear lift coefficients share the work
// (docs/model.md §2.2, "double-count trap").
enum class CoriolisForm {
  // Z_uw, Z_uq, M_uw, M_uq, Y_uv, ... are totals (Munk moment inside); the u-linear part of
  // C_A(nu_r) nu_r is not added again. Healey/Silvestre form; the default.
  Totals,
  // The full C_A(nu_r) nu_r is added and the hull lift uses the viscous-only parts of the totals
  // (M_uw,v = M_uw - (X_udot - Z_wdot), Z_uq,v = Z_uq + X_udot, ...), derived by Hydrodynamics from the
  // same totals. Produces the same forces as Totals; it exists to make that equivalence testable.
  FullAddedMass,
};

// Always the totals (model.md §1.4), whichever CoriolisForm is chosen.
struct HydroCoefficients {
  // Added mass [kg, kg m, kg m^2] (Table A.2; Z_qdot = M_wdot symmetrised, model.md §1.3).
  double X_udot = 0, Y_vdot = 0, Y_rdot = 0, Z_wdot = 0, Z_qdot = 0;
  double K_pdot = 0, M_wdot = 0, M_qdot = 0, N_vdot = 0, N_rdot = 0;

  // Surge [kg/m or kg]: X = X_uu u|u| + X_ww w^2 + X_vv v^2 + X_qq q^2 + X_rr r^2 + X_wq w q + fins.
  double X_uu = 0, X_ww = 0, X_vv = 0, X_qq = 0, X_rr = 0, X_wq = 0;
  // Sway and yaw (linear lift totals and cross-flow).
  double Y_uv = 0, Y_ur = 0, Y_vv = 0, Y_rr = 0;  // Y_vv, Y_rr multiply v|v|, r|r|
  double N_uv = 0, N_ur = 0, N_vv = 0, N_rr = 0;  // N_vv, N_rr multiply v|v|, r|r|
  // Heave and pitch (model.md §1.4, Set A or B).
  double Z_uw = 0, Z_uq = 0, Z_ww = 0;  // Z_ww multiplies w|w|
  double M_uw = 0, M_uq = 0, M_qq = 0;  // M_qq multiplies q|q|
  // Roll damping (no data in the thesis; estimates): K = K_p p + K_pp p|p|.
  double K_p = 0, K_pp = 0;

  // Control surfaces: forces multiply u_r|u_r| * delta (lift), u_r^2 * delta^2 (drag).
  double Z_ds = 0, M_ds = 0, Y_dr = 0, N_dr = 0;
  double X_dsds = 0, X_drdr = 0, X_wds = 0, X_qds = 0;
  bool operator==(const HydroCoefficients&) const = default;
};

struct FinParams {
  // Lift grows linearly up to the stall angle and collapses smoothly to zero at 90 degrees beyond it.
  double stall_angle = 0.436332;  // [rad]
  bool operator==(const FinParams&) const = default;
};

// The two estimates of the missing linear terms a vehicle file carries (model.md §1.4).
inline constexpr std::array<std::string_view, 2> kLinearSets = {"A", "B"};

struct VehicleParams {
  std::string name = "unnamed";
  std::string source;      // file it was loaded from (for messages)
  std::string linear_set;  // "A" or "B": which estimate of the missing linear terms (model.md §1.4)

  double mass = 0;              // m [kg]
  Vec3 inertia = Vec3::Zero();  // I_x, I_y, I_z about the CG [kg m^2] (products of inertia zero)
  Vec3 r_G = Vec3::Zero();      // centre of gravity in the body frame [m]
  Vec3 r_B = Vec3::Zero();      // centre of buoyancy in the body frame [m] (z < 0: above the CG)
  double gravity = 9.81;        // g [m/s^2]; W = m g
  double delta_weight = 0;      // W - B [N]; 0 = neutrally buoyant (default, model.md §1.3)
  double length = 0;            // hull length L [m] (prime system, rendering, strip theory)
  double water_density = 1030;  // rho [kg/m^3]

  CoriolisForm coriolis_form = CoriolisForm::Totals;
  HydroCoefficients hydro;
  FinParams fins;

  double weight() const { return mass * gravity; }
  double buoyancy() const { return weight() - delta_weight; }
  bool operator==(const VehicleParams&) const = default;
};

}  // namespace divesim::model
