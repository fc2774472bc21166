// Strip model of wave loads along a slender hull (docs/model.md §5). The hull is cut into N stations
// at body x_i (x forward, CG at 0) with cross-section area A_i and width dx. Each station sees the
// wave orbital motion at its own NED position, so the sum filters short waves (a uniform hull in head
// seas gives F ~ sin(kL/2)/(kL/2)) and a moving hull sees the encounter frequency.
//
// Loads, body frame, per station (a_b = R^T a_ned, the local orbital acceleration):
//   dF_z,i = (rho A_i + m_z,i) a_b,z dx   Froude-Krylov (dynamic pressure) + added-mass inertia,
//   dF_y,i = (rho A_i + m_y,i) a_b,y dx   the same in sway,
//   dF_x,i = (rho A_i + m_x,i) a_b,x dx   and along the hull,
// with the added mass per unit length distributed like the sections (slender-body theory):
// m_z,i = -Z_wdot A_i / V, m_y,i = -Y_vdot A_i / V, m_x,i = -X_udot A_i / V; for a uniform hull
// m_z,i = -Z_wdot / L, model.md's form. Moments about the CG from forces at (x_i, 0, 0):
//   M_y = -sum x_i dF_z,i   (a downward force at the bow, x_i > 0, pitches the nose down: M_y < 0,
//                            theta > 0 is nose up, body z down),
//   N   = +sum x_i dF_y,i   (a starboard force at the bow yaws to starboard).
// No roll moment: the stations have no lateral extent.
//
// The orbital velocity the lift and cross-flow terms see is fitted, least squares over the wet
// stations, by a rigid water motion: body-frame velocity (u0, v0, w0) at the CG plus a rotation
//   w_w(x) ~ w0 - q_w x,   v_w(x) ~ v0 + r_w x,
// i.e. q_w = -sum (x_i - xm)(w_i - wm) / sum (x_i - xm)^2 (= -sum x_i w_i / sum x_i^2 for stations
// symmetric about the CG), r_w likewise with +, matching the rigid-body point velocity
// w(x) = w - q x, v(x) = v + r x. The plant uses nu_r = nu - [R^T current_ned; rotation_body], so
// (u0, v0, w0) goes back to NED and into current_ned and (0, q_w, r_w) into rotation_body.
// The orbital accelerations are NOT put into Flow::current_accel_ned: their added-mass inertia is
// already inside the m_*,i terms above, and the plant would count it twice.
//
// A station above the local free surface (NED z_i < -zeta) is dry: it carries no load and is left
// out of the fit.
#pragma once

#include <vector>

#include "model/types.hpp"
#include "world/wave_field.hpp"

namespace divesim::world {

struct HullStations {
  std::vector<double> x;     // station centres, body x [m], stern first
  std::vector<double> area;  // cross-section areas A_i [m^2]; sum A_i dx = displaced volume
  double dx = 0.0;           // station width [m]
  double volume = 0.0;       // displaced volume V [m^3]
};

// N equal sections over [x_center - L/2, x_center + L/2].
HullStations uniform_hull(double length, double volume, int stations, double x_center = 0.0);
// Sections shaped like `relative_area` (one value per station, stern first, any scale, >= 0 with a
// positive sum), scaled so that they displace `volume`.
HullStations shaped_hull(double length, double volume, const std::vector<double>& relative_area,
                         double x_center = 0.0);

struct StripCoefficients {
  double water_density = 1030.0;                    // rho [kg/m^3]
  double X_udot = 0.0, Y_vdot = 0.0, Z_wdot = 0.0;  // added-mass derivatives of the whole hull [kg] (<= 0)
};

struct WaveLoads {
  model::Vec6 wrench_body = model::Vec6::Zero();    // [X Y Z K M N] [N, N m]
  model::Vec3 velocity_ned = model::Vec3::Zero();   // fitted orbital velocity at the CG [m/s]
  model::Vec3 rotation_body = model::Vec3::Zero();  // (0, q_w, r_w) [rad/s]
  int wet_stations = 0;
};

// eta = [x y z phi theta psi] of the CG (NED, radians).
WaveLoads strip_wave_loads(const HullStations& hull, const StripCoefficients& coeffs, const WaveField& waves,
                           const model::Vec6& eta, double t);

}  // namespace divesim::world
