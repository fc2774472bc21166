#include "model/cross_flow.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace divesim::model {
namespace {

using Point = std::pair<double, double>;

// Drag coefficient of an infinite circular cylinder against Reynolds number, with the drag crisis
// near Re = 3e5 (MSS cylinderDrag.m, digitised from Hoerner, Fluid-Dynamic Drag, 1965).
constexpr std::array<Point, 28> kCylinderCd = {{
    {10211.0405297256, 1.20769}, {15543.5423211490, 1.20369}, {24434.8681540938, 1.20823},
    {35719.8807222993, 1.21060}, {60880.7508493947, 1.21093}, {86174.7436190610, 1.20901},
    {118086.431856986, 1.21134}, {149262.255516420, 1.21148}, {214708.876786124, 1.21171},
    {230940.445891927, 1.20109}, {271581.385758833, 1.16918}, {297098.185911873, 1.11163},
    {325252.018159382, 1.00926}, {361942.848517458, 0.89411}, {409798.156149477, 0.70855},
    {475302.392082697, 0.53155}, {524734.960427919, 0.40785}, {578921.928291835, 0.32683},
    {638292.879987135, 0.28422}, {744046.366191920, 0.29711}, {853237.628592033, 0.32280},
    {1068685.70450627, 0.38909}, {1393381.37138896, 0.47033}, {1831850.38455424, 0.53878},
    {2258395.50114555, 0.58372}, {2899011.91287642, 0.62868}, {3663279.03082383, 0.64803},
    {4937305.49552761, 0.67808},
}};

// Finite-length correction kappa against the aspect ratio L/D, below and above the critical
// Reynolds number (same source).
constexpr std::array<Point, 7> kKappaSubcritical = {
    {{2, 0.58}, {5, 0.62}, {10, 0.68}, {20, 0.74}, {40, 0.82}, {50, 0.87}, {100, 0.98}}};
constexpr std::array<Point, 7> kKappaSupercritical = {
    {{2, 0.80}, {5, 0.80}, {10, 0.82}, {20, 0.90}, {40, 0.98}, {50, 0.99}, {100, 1.00}}};
constexpr double kCriticalReynolds = 2e5;

// Piecewise-linear interpolation, held constant beyond the ends of the table.
template <std::size_t N>
double interpolate(const std::array<Point, N>& table, double x) {
  if (x <= table.front().first) return table.front().second;
  if (x >= table.back().first) return table.back().second;
  const auto hi = std::upper_bound(table.begin(), table.end(), x,
                                   [](double value, const Point& p) { return value < p.first; });
  const auto lo = hi - 1;
  return lo->second + (hi->second - lo->second) * (x - lo->first) / (hi->first - lo->first);
}

}  // namespace

CrossFlowDrag::CrossFlowDrag(double length, double diameter, double rho, double kinematic_viscosity,
                             int strips)
    : length_(length),
      diameter_(diameter),
      rho_(rho),
      kinematic_viscosity_(kinematic_viscosity),
      dx_(length / strips),
      kappa_subcritical_(interpolate(kKappaSubcritical, length / diameter)),
      kappa_supercritical_(interpolate(kKappaSupercritical, length / diameter)) {
  if (!(length > 0.0) || !(diameter > 0.0) || !(kinematic_viscosity > 0.0) || strips < 1) {
    throw std::invalid_argument(
        "CrossFlowDrag: length, diameter and viscosity must be positive, strips >= 1");
  }
  stations_.reserve(static_cast<std::size_t>(strips) + 1);
  for (int i = 0; i <= strips; ++i) stations_.push_back(-0.5 * length + i * dx_);
}

double CrossFlowDrag::section_drag_coefficient(double cross_flow_speed) const {
  // MSS takes the hull length as the length of this Reynolds number.
  const double re = cross_flow_speed * length_ / kinematic_viscosity_;
  const double kappa = re < kCriticalReynolds ? kappa_subcritical_ : kappa_supercritical_;
  return interpolate(kCylinderCd, re) * kappa;
}

Vec6 CrossFlowDrag::wrench(const Vec6& nu_r) const {
  const double v = nu_r(1), w = nu_r(2), q = nu_r(4), r = nu_r(5);
  const double cd = section_drag_coefficient(std::sqrt(v * v + w * w));
  const double k = 0.5 * rho_ * diameter_ * cd * dx_;
  double y = 0.0, z = 0.0, m = 0.0, n = 0.0;
  for (const double x : stations_) {
    const double vh = v + x * r;
    const double wv = w - x * q;
    const double fh = std::abs(vh) * vh;
    const double fv = std::abs(wv) * wv;
    y -= fh;
    z -= fv;
    m += x * fv;  // dM = -x dZ
    n -= x * fh;
  }
  Vec6 out;
  out << 0.0, k * y, k * z, 0.0, k * m, k * n;
  return out;
}

}  // namespace divesim::model
