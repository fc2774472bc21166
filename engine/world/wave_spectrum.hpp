// Wave spectra for irregular long-crested seas (docs/model.md §5; MSS waveSpectrum.m; ITTC 1978;
// Hasselmann et al. 1973):
//   Pierson-Moskowitz (ITTC, modal period T_p):  S(w) = A w^-5 exp(-B w^-4),
//     with w_p = 2 pi / T_p, A = (5/16) H_s^2 w_p^4, B = (5/4) w_p^4
//     (= 487 H_s^2 / T_p^4 and 1949 / T_p^4 with the constants rounded), so m0 = A / (4B) = H_s^2 / 16.
//   JONSWAP:  S_J(w) = C(gamma) S_PM(w) gamma^exp(-(w - w_p)^2 / (2 s^2 w_p^2)),
//     s = sigma_low for w <= w_p and sigma_high above; C(gamma) is computed numerically so that m0 is
//     again exactly H_s^2 / 16 (DNV's closed form 1 - 0.287 ln gamma: 0.657 vs 0.656 at gamma = 3.3).
// S is one-sided, in m^2 s/rad, over the circular frequency w [rad/s].
#pragma once

#include <string_view>

namespace divesim::world {

enum class SpectrumKind { PiersonMoskowitz, Jonswap };

struct SpectrumParams {
  SpectrumKind kind = SpectrumKind::PiersonMoskowitz;
  double significant_height = 1.0;  // H_s [m]
  double peak_period = 8.0;         // modal (peak) period T_p [s]
  double gamma = 3.3;               // JONSWAP peak enhancement [-]
  double sigma_low = 0.07;          // JONSWAP peak width below w_p [-]
  double sigma_high = 0.09;         // JONSWAP peak width above w_p [-]
  bool operator==(const SpectrumParams&) const = default;
};

void validate(const SpectrumParams& p);                       // throws std::invalid_argument
SpectrumKind spectrum_kind_from_name(std::string_view name);  // "pierson_moskowitz" | "jonswap"

class WaveSpectrum {
 public:
  explicit WaveSpectrum(const SpectrumParams& params);

  const SpectrumParams& params() const { return params_; }
  double peak_frequency() const { return omega_p_; }         // w_p [rad/s]
  double density(double omega) const;                        // S(w) [m^2 s/rad]; 0 for w <= 0
  double zeroth_moment() const;                              // m0 = H_s^2 / 16 [m^2]
  double jonswap_normalisation() const { return c_gamma_; }  // C(gamma); 1 for PM

 private:
  double pm_density(double omega) const;
  double peak_enhancement(double omega) const;

  SpectrumParams params_;
  double omega_p_, a_, b_;
  double c_gamma_ = 1.0;
};

// Composite Simpson rule of S over [lo, hi] with `intervals` (even) sub-intervals [m^2].
double integrate(const WaveSpectrum& s, double lo, double hi, int intervals);

}  // namespace divesim::world
