#include "world/wave_spectrum.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace divesim::world {

namespace {
// The unnormalised JONSWAP m0 integrates a smooth bump whose tail decays as w^-5: over [0.3 w_p, 30 w_p]
// the tail left out holds 1.5e-6 of m0 and 6000 Simpson intervals resolve the peak; tests/unit/env
// checks the resulting m0 against an independent log-grid quadrature.
constexpr double kNormLo = 0.3, kNormHi = 30.0;
constexpr int kNormIntervals = 6000;
}  // namespace

void validate(const SpectrumParams& p) {
  if (!(p.significant_height > 0.0) || !std::isfinite(p.significant_height))
    throw std::invalid_argument("wave spectrum: significant_height must be > 0 m");
  if (!(p.peak_period > 0.0) || !std::isfinite(p.peak_period))
    throw std::invalid_argument("wave spectrum: peak_period must be > 0 s");
  if (p.kind == SpectrumKind::Jonswap) {
    if (!(p.gamma >= 1.0 && p.gamma <= 10.0))
      throw std::invalid_argument("wave spectrum: JONSWAP gamma must be in [1, 10], got " +
                                  std::to_string(p.gamma));
    if (!(p.sigma_low > 0.0 && p.sigma_high > 0.0))
      throw std::invalid_argument("wave spectrum: JONSWAP sigma_low and sigma_high must be > 0");
  }
}

SpectrumKind spectrum_kind_from_name(std::string_view name) {
  if (name == "pierson_moskowitz") return SpectrumKind::PiersonMoskowitz;
  if (name == "jonswap") return SpectrumKind::Jonswap;
  throw std::invalid_argument("unknown wave spectrum \"" + std::string(name) +
                              "\" (expected \"pierson_moskowitz\" or \"jonswap\")");
}

WaveSpectrum::WaveSpectrum(const SpectrumParams& params) : params_(params) {
  validate(params_);
  omega_p_ = 2.0 * std::numbers::pi / params_.peak_period;
  const double wp4 = std::pow(omega_p_, 4);
  const double hs = params_.significant_height;
  a_ = 5.0 / 16.0 * hs * hs * wp4;
  b_ = 5.0 / 4.0 * wp4;
  if (params_.kind == SpectrumKind::Jonswap) {
    c_gamma_ = 1.0;  // density() below then returns the unnormalised product
    const double m0_raw = integrate(*this, kNormLo * omega_p_, kNormHi * omega_p_, kNormIntervals);
    c_gamma_ = zeroth_moment() / m0_raw;
  }
}

double WaveSpectrum::pm_density(double omega) const {
  if (!(omega > 0.0)) return 0.0;
  const double w4 = omega * omega * omega * omega;
  return a_ / (w4 * omega) * std::exp(-b_ / w4);
}

double WaveSpectrum::peak_enhancement(double omega) const {
  const double s = omega <= omega_p_ ? params_.sigma_low : params_.sigma_high;
  const double d = (omega - omega_p_) / (s * omega_p_);
  return std::pow(params_.gamma, std::exp(-0.5 * d * d));
}

double WaveSpectrum::density(double omega) const {
  if (params_.kind == SpectrumKind::PiersonMoskowitz) return pm_density(omega);
  return c_gamma_ * pm_density(omega) * peak_enhancement(omega);
}

double WaveSpectrum::zeroth_moment() const {
  return params_.significant_height * params_.significant_height / 16.0;
}

double integrate(const WaveSpectrum& s, double lo, double hi, int intervals) {
  if (intervals < 2 || intervals % 2 != 0)
    throw std::invalid_argument("integrate: intervals must be even and >= 2");
  if (!(hi > lo)) throw std::invalid_argument("integrate: need hi > lo");
  const double h = (hi - lo) / intervals;
  double sum = s.density(lo) + s.density(hi);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * s.density(lo + i * h);
  return sum * h / 3.0;
}

}  // namespace divesim::world
