// Cross-flow drag of a slender cylindrical hull by strip theory (Fossen 2021 §6.6; MSS
// crossFlowDrag.m with its 'cylinder' drag model, cylinderDrag.m): each of the equally spaced
// stations x_i along the hull sees the local transverse flow v + x_i r (sway) and w - x_i q (heave)
// and resists it with the 2-D drag of a circular cylinder of diameter D,
//   dY = -1/2 rho D C_d,2D |v + x r| (v + x r) dx,  dN = x dY,
//   dZ = -1/2 rho D C_d,2D |w - x q| (w - x q) dx,  dM = -x dZ.
// (MSS writes the heave strip as w + x q with dM = x dZ: the same sum with x -> -x, since the
// stations are symmetric about the origin.)
// C_d,2D = C_d(Re) kappa(L/D): the drag of an infinite cylinder against the Reynolds number of the
// cross-flow speed, times the finite-length correction (sub- or supercritical).
// The stations, spacing and kappa are fixed at construction; evaluating allocates nothing.
#pragma once

#include <vector>

#include "model/types.hpp"

namespace divesim::model {

class CrossFlowDrag {
 public:
  // length L, diameter D [m]; strips: stations at x = -L/2 + i L/strips, i = 0..strips, each with
  // weight L/strips (MSS's rectangle sum over both end points).
  CrossFlowDrag(double length, double diameter, double rho, double kinematic_viscosity, int strips);

  // [0, Y, Z, 0, M, N] on the right-hand side for the relative velocity nu_r.
  Vec6 wrench(const Vec6& nu_r) const;

  // C_d,2D for this cross-flow speed sqrt(v_r^2 + w_r^2) [m/s].
  double section_drag_coefficient(double cross_flow_speed) const;

  const std::vector<double>& stations() const { return stations_; }

 private:
  double length_, diameter_, rho_, kinematic_viscosity_, dx_;
  double kappa_subcritical_, kappa_supercritical_;
  std::vector<double> stations_;
};

}  // namespace divesim::model
