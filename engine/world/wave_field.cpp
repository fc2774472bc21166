#include "world/wave_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace divesim::world {

WaveComponent regular_wave(double amplitude, double period, double direction, double phase, double gravity) {
  if (!(amplitude >= 0.0) || !std::isfinite(amplitude))
    throw std::invalid_argument("regular wave: amplitude must be finite and >= 0 m");
  if (!(period > 0.0) || !std::isfinite(period))
    throw std::invalid_argument("regular wave: period must be > 0 s");
  if (!(gravity > 0.0)) throw std::invalid_argument("regular wave: gravity must be > 0");
  const double omega = 2.0 * std::numbers::pi / period;
  return {amplitude, omega, omega * omega / gravity, direction, phase};
}

void validate(const IrregularSeaParams& p) {
  validate(p.spectrum);
  if (p.components < 1 || p.components > 10000)
    throw std::invalid_argument("irregular sea: components must be in [1, 10000], got " +
                                std::to_string(p.components));
  if (!(p.omega_min_factor > 0.0 && p.omega_max_factor > p.omega_min_factor))
    throw std::invalid_argument("irregular sea: need 0 < omega_min_factor < omega_max_factor");
  if (!std::isfinite(p.direction)) throw std::invalid_argument("irregular sea: direction must be finite");
}

std::vector<WaveComponent> sample_components(const WaveSpectrum& spectrum, const IrregularSeaParams& p,
                                             Rng& rng, double gravity) {
  validate(p);
  const double lo = p.omega_min_factor * spectrum.peak_frequency();
  const double hi = p.omega_max_factor * spectrum.peak_frequency();
  const double dw = (hi - lo) / p.components;
  std::vector<WaveComponent> out;
  out.reserve(static_cast<std::size_t>(p.components));
  for (int i = 0; i < p.components; ++i) {
    const double omega = lo + (i + uniform01(rng)) * dw;
    const double phase = 2.0 * std::numbers::pi * uniform01(rng);
    out.push_back(
        {std::sqrt(2.0 * spectrum.density(omega) * dw), omega, omega * omega / gravity, p.direction, phase});
  }
  return out;
}

WaveField::WaveField(std::vector<WaveComponent> components) : components_(std::move(components)) {
  directions_.reserve(components_.size());
  for (const WaveComponent& c : components_)
    directions_.push_back({std::cos(c.direction), std::sin(c.direction)});
}

double WaveField::elevation(double x, double y, double t) const {
  double zeta = 0.0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const double chi = c.wavenumber * (x * directions_[i].c + y * directions_[i].s) - c.omega * t + c.phase;
    zeta += c.amplitude * std::cos(chi);
  }
  return zeta;
}

WaterMotion WaveField::motion(const model::Vec3& p, double t) const {
  WaterMotion m;
  const double depth = std::max(p.z(), 0.0);
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const double cb = directions_[i].c, sb = directions_[i].s;
    const double chi = c.wavenumber * (p.x() * cb + p.y() * sb) - c.omega * t + c.phase;
    const double decay = std::exp(-c.wavenumber * depth);
    const double v = c.amplitude * c.omega * decay;  // velocity amplitude
    const double acc = v * c.omega;                  // acceleration amplitude
    const double cc = std::cos(chi), sc = std::sin(chi);
    m.velocity_ned += model::Vec3(v * cc * cb, v * cc * sb, -v * sc);
    m.acceleration_ned += model::Vec3(acc * sc * cb, acc * sc * sb, acc * cc);
    m.elevation += c.amplitude * cc;
  }
  return m;
}

void WaveField::motion_along(const model::Vec3& p0, const model::Vec3& step, double t,
                             std::span<WaterMotion> out) const {
  for (WaterMotion& m : out) m = WaterMotion{};
  if (out.empty()) return;
  const std::size_t n = out.size();
  // Points above the mean level hold the z = 0 attenuation, which breaks the geometric sequence:
  // such lines (a broaching hull) take the direct exp per point.
  const double z_last = p0.z() + static_cast<double>(n - 1) * step.z();
  const bool submerged = p0.z() >= 0.0 && z_last >= 0.0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const WaveComponent& c = components_[i];
    const double cb = directions_[i].c, sb = directions_[i].s;
    const double chi0 = c.wavenumber * (p0.x() * cb + p0.y() * sb) - c.omega * t + c.phase;
    const double dchi = c.wavenumber * (step.x() * cb + step.y() * sb);
    double cc = std::cos(chi0), sc = std::sin(chi0);
    const double cd = std::cos(dchi), sd = std::sin(dchi);
    const double amp_v = c.amplitude * c.omega;
    double decay = submerged ? std::exp(-c.wavenumber * p0.z()) : 0.0;
    const double ratio = submerged ? std::exp(-c.wavenumber * step.z()) : 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double d =
          submerged ? decay
                    : std::exp(-c.wavenumber * std::max(p0.z() + static_cast<double>(j) * step.z(), 0.0));
      const double v = amp_v * d;
      const double acc = v * c.omega;
      WaterMotion& m = out[j];
      m.velocity_ned += model::Vec3(v * cc * cb, v * cc * sb, -v * sc);
      m.acceleration_ned += model::Vec3(acc * sc * cb, acc * sc * sb, acc * cc);
      m.elevation += c.amplitude * cc;
      // chi_{j+1} = chi_j + dchi: rotate (cos, sin) by dchi.
      const double next_c = cc * cd - sc * sd;
      sc = sc * cd + cc * sd;
      cc = next_c;
      decay *= ratio;
    }
  }
}

double WaveField::variance() const {
  double v = 0.0;
  for (const WaveComponent& c : components_) v += 0.5 * c.amplitude * c.amplitude;
  return v;
}

}  // namespace divesim::world
