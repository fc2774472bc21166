// The controller's own (nominal) dive-plane pitch model, for the model-based laws: backstepping's
// step 3 and the PID's hydrostatic feed-forward (model.md §2.3, §3c, §3d):
//   J q_dot = M_uw u w + M_uq u q + M_qq q|q| - BG_B sin(theta) + M_ds u^2 delta_s,  J = I_y - M_qdot.
// It is deliberately separate from the plant's parameters so plant/model mismatch can be studied;
// the defaults are INFANTE's Set B values (assets/vehicles/infante.toml).
#pragma once

#include "control/parameter_table.hpp"

namespace divesim::control {

struct NominalPitchModel {
  double M_uw = 3857.0;    // [kg]
  double M_uq = -12607.0;  // [kg m]
  double M_qq = -2800.0;   // [kg m^2], multiplies q|q|
  double BG_B = 897.8;     // pitch restoring stiffness (z_G W - z_B B) [N m/rad]
  double M_ds = -791.3;    // [kg], multiplies u^2 delta_s
  double J = 3392.3;       // I_y - M_qdot [kg m^2]

  // Registers the six values as parameters "M_uw", "M_uq", "M_qq", "BG_B", "M_ds", "J_pitch".
  void add_parameters(ParameterTable& table);

  // Hydrodynamic and hydrostatic pitch moment without the fin [N m].
  double unforced_moment(double u, double w, double q, double theta) const;
  // Fin moment per radian of stern plane at speed u [N m/rad] (negative: positive delta_s pitches down).
  double fin_moment_per_rad(double u) const { return M_ds * u * u; }
};

}  // namespace divesim::control
