#include "control/pitch_model.hpp"

#include <cmath>

namespace divesim::control {

void NominalPitchModel::add_parameters(ParameterTable& t) {
  t.add("M_uw", "kg", "model: pitch moment per u*w (Munk moment inside)", -1e5, 1e5, &M_uw);
  t.add("M_uq", "kg m", "model: pitch damping per u*q", -1e6, 0.0, &M_uq);
  t.add("M_qq", "kg m^2", "model: quadratic pitch damping, multiplies q|q|", -1e6, 0.0, &M_qq);
  t.add("BG_B", "N m/rad", "model: hydrostatic pitch stiffness (z_G W - z_B B)", 0.0, 1e5, &BG_B);
  t.add("M_ds", "kg", "model: stern-plane moment per u^2*delta_s (negative: delta_s > 0 dives)", -1e5, -1.0,
        &M_ds);
  t.add("J_pitch", "kg m^2", "model: pitch inertia with added mass, I_y - M_qdot", 1.0, 1e6, &J);
}

double NominalPitchModel::unforced_moment(double u, double w, double q, double theta) const {
  return M_uw * u * w + M_uq * u * q + M_qq * q * std::abs(q) - BG_B * std::sin(theta);
}

}  // namespace divesim::control
