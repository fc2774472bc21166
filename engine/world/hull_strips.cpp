#include "world/hull_strips.hpp"

#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "model/kinematics.hpp"

namespace divesim::world {

namespace {
void check_hull(double length, double volume, std::size_t stations) {
  if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("hull: length must be > 0 m");
  if (!(volume > 0.0) || !std::isfinite(volume)) throw std::invalid_argument("hull: volume must be > 0 m^3");
  if (stations < 2 || stations > 1000)
    throw std::invalid_argument("hull: stations must be in [2, 1000], got " + std::to_string(stations));
}
}  // namespace

HullStations uniform_hull(double length, double volume, int stations, double x_center) {
  if (stations < 2)
    throw std::invalid_argument("hull: stations must be in [2, 1000], got " + std::to_string(stations));
  return shaped_hull(length, volume, std::vector<double>(static_cast<std::size_t>(stations), 1.0), x_center);
}

HullStations shaped_hull(double length, double volume, const std::vector<double>& relative_area,
                         double x_center) {
  const std::size_t n = relative_area.size();
  check_hull(length, volume, n);
  double sum = 0.0;
  for (double r : relative_area) {
    if (!(r >= 0.0) || !std::isfinite(r))
      throw std::invalid_argument("hull: relative areas must be finite and >= 0");
    sum += r;
  }
  if (!(sum > 0.0)) throw std::invalid_argument("hull: relative areas must not all be 0");
  HullStations h;
  h.dx = length / static_cast<double>(n);
  h.volume = volume;
  h.x.resize(n);
  h.area.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    h.x[i] = x_center - 0.5 * length + (static_cast<double>(i) + 0.5) * h.dx;
    h.area[i] = volume * relative_area[i] / (sum * h.dx);
  }
  return h;
}

WaveLoads strip_wave_loads(const HullStations& hull, const StripCoefficients& c, const WaveField& waves,
                           const model::Vec6& eta, double t) {
  WaveLoads out;
  if (waves.empty() || hull.x.empty()) return out;
  const model::Mat3 r = model::rotation_zyx(eta(3), eta(4), eta(5));
  const model::Vec3 cg = eta.head<3>();
  const model::Vec3 axis = r.col(0);  // body x in NED

  // The stations are equally spaced along the hull axis (uniform_hull, shaped_hull), so the field
  // is evaluated along that line in one pass.
  constexpr std::size_t kInline = 32;
  std::array<WaterMotion, kInline> inline_motion;
  std::vector<WaterMotion> heap_motion;
  std::span<WaterMotion> motion(inline_motion.data(), hull.x.size());
  if (hull.x.size() > kInline) {
    heap_motion.resize(hull.x.size());
    motion = heap_motion;
  }
  waves.motion_along(cg + hull.x.front() * axis, hull.dx * axis, t, motion);

  // Sums for the least-squares fit of the rigid water motion.
  double n = 0, sx = 0, sxx = 0, su = 0, sv = 0, sw = 0, sxv = 0, sxw = 0;
  for (std::size_t i = 0; i < hull.x.size(); ++i) {
    const double xi = hull.x[i];
    const model::Vec3 p = cg + xi * axis;
    const WaterMotion& m = motion[i];
    if (p.z() <= -m.elevation) continue;  // dry station
    const model::Vec3 vel = r.transpose() * m.velocity_ned;
    const model::Vec3 acc = r.transpose() * m.acceleration_ned;

    const double share = hull.area[i] / hull.volume;  // this station's share of the added mass, per metre
    const double dm_x = (c.water_density * hull.area[i] - c.X_udot * share) * hull.dx;
    const double dm_y = (c.water_density * hull.area[i] - c.Y_vdot * share) * hull.dx;
    const double dm_z = (c.water_density * hull.area[i] - c.Z_wdot * share) * hull.dx;
    const double fx = dm_x * acc.x(), fy = dm_y * acc.y(), fz = dm_z * acc.z();
    out.wrench_body(0) += fx;
    out.wrench_body(1) += fy;
    out.wrench_body(2) += fz;
    out.wrench_body(4) -= xi * fz;
    out.wrench_body(5) += xi * fy;

    n += 1;
    sx += xi;
    sxx += xi * xi;
    su += vel.x();
    sv += vel.y();
    sw += vel.z();
    sxv += xi * vel.y();
    sxw += xi * vel.z();
  }
  out.wet_stations = static_cast<int>(n);
  if (n == 0) return out;

  const double xm = sx / n;
  const double cxx = sxx - n * xm * xm;  // sum (x_i - xm)^2
  double v0 = sv / n, w0 = sw / n;
  double q_w = 0.0, r_w = 0.0;
  if (n >= 2 && cxx > 1e-12) {
    q_w = -(sxw - xm * sw) / cxx;
    r_w = (sxv - xm * sv) / cxx;
    // Evaluate the fitted lines at the CG (x = 0) rather than at the wet centroid xm.
    w0 += q_w * xm;
    v0 -= r_w * xm;
  }
  out.velocity_ned = r * model::Vec3(su / n, v0, w0);
  out.rotation_body = model::Vec3(0.0, q_w, r_w);
  return out;
}

}  // namespace divesim::world
