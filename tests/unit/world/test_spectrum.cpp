// PM and JONSWAP spectra integrate to the significant wave height (m0 = H_s^2 / 16), peak at the
// modal period, match the rounded ITTC constants of docs/model.md §5, and the sampled components
// carry the spectrum's variance in their amplitudes and in a time record of the elevation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/units.hpp"
#include "env_test_support.hpp"
#include "stats.hpp"
#include "world/wave_field.hpp"
#include "world/wave_spectrum.hpp"

namespace divesim::world {
namespace {

using test_support::kPi;

SpectrumParams sea(SpectrumKind kind, double hs, double tp) {
  SpectrumParams p;
  p.kind = kind;
  p.significant_height = hs;
  p.peak_period = tp;
  return p;
}

// An integration independent of the one WaveSpectrum normalises with: trapezoids on a log grid over
// a wider band, 2e5 points.
double log_trapezoid_m0(const WaveSpectrum& s) {
  const double lo = std::log(0.05 * s.peak_frequency()), hi = std::log(200.0 * s.peak_frequency());
  const int n = 200000;
  const double h = (hi - lo) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = std::exp(lo + i * h);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * s.density(w) * w;  // d(omega) = omega d(ln omega)
  }
  return sum * h;
}

TEST(Spectrum, PiersonMoskowitzIntegratesToSignificantHeight) {
  for (double hs : {0.5, 1.25, 4.0}) {
    for (double tp : {5.0, 7.5, 12.0}) {
      const WaveSpectrum s(sea(SpectrumKind::PiersonMoskowitz, hs, tp));
      EXPECT_NEAR(log_trapezoid_m0(s) / (hs * hs / 16.0), 1.0, 1e-5) << "Hs " << hs << " Tp " << tp;
      EXPECT_NEAR(
          integrate(s, 0.2 * s.peak_frequency(), 60.0 * s.peak_frequency(), 20000) / s.zeroth_moment(), 1.0,
          1e-4);
    }
  }
}

TEST(Spectrum, JonswapIntegratesToSignificantHeight) {
  for (double gamma : {1.0, 2.0, 3.3, 7.0}) {
    SpectrumParams p = sea(SpectrumKind::Jonswap, 1.25, 7.5);
    p.gamma = gamma;
    const WaveSpectrum s(p);
    EXPECT_NEAR(log_trapezoid_m0(s) / (1.25 * 1.25 / 16.0), 1.0, 1e-4) << "gamma " << gamma;
  }
}

TEST(Spectrum, PiersonMoskowitzMatchesTheRoundedIttcConstants) {
  // model.md: S = A w^-5 exp(-B / w^4), A = 487 Hs^2 / T0^4, B = 1949 / T0^4. The exact forms give
  // 487.05 and 1948.2: the 0.8 / T0^4 difference in B changes S by 0.8 / (T0 w)^4, below 0.1 % from
  // 0.85 w_p up and growing as w^-4 on the (nearly empty) low-frequency flank.
  const double hs = 2.0, t0 = 9.0;
  const WaveSpectrum s(sea(SpectrumKind::PiersonMoskowitz, hs, t0));
  const double a = 487.0 * hs * hs / std::pow(t0, 4), b = 1949.0 / std::pow(t0, 4);
  for (double w : {0.6, 0.7, 1.0, 2.0}) {
    const double ittc = a / std::pow(w, 5) * std::exp(-b / std::pow(w, 4));
    EXPECT_NEAR(s.density(w) / ittc, 1.0, 1.5e-3) << "omega " << w;
  }
}

TEST(Spectrum, PeaksAtTheModalFrequency) {
  for (SpectrumKind kind : {SpectrumKind::PiersonMoskowitz, SpectrumKind::Jonswap}) {
    const WaveSpectrum s(sea(kind, 1.25, 7.5));
    EXPECT_NEAR(s.peak_frequency(), 2.0 * kPi / 7.5, 1e-15);
    double best_w = 0.0, best = 0.0;
    for (int i = 1; i < 40000; ++i) {
      const double w = 1e-4 * i;
      if (s.density(w) > best) {
        best = s.density(w);
        best_w = w;
      }
    }
    EXPECT_NEAR(best_w, s.peak_frequency(), 2e-4);
  }
}

TEST(Spectrum, JonswapPeakEnhancementAndNormalisation) {
  const WaveSpectrum pm(sea(SpectrumKind::PiersonMoskowitz, 1.25, 7.5));
  const WaveSpectrum js(sea(SpectrumKind::Jonswap, 1.25, 7.5));
  const double c = js.jonswap_normalisation();
  // DNV-RP-C205's closed-form normalisation 1 - 0.287 ln(gamma) = 0.657 for gamma = 3.3.
  EXPECT_NEAR(c, 1.0 - 0.287 * std::log(3.3), 0.01);
  const double wp = js.peak_frequency();
  EXPECT_NEAR(js.density(wp) / pm.density(wp), 3.3 * c, 1e-12);
  // Far from the peak the enhancement vanishes: only the normalisation is left.
  EXPECT_NEAR(js.density(3.0 * wp) / pm.density(3.0 * wp), c, 1e-9);
  // gamma = 1 is Pierson-Moskowitz.
  SpectrumParams one = sea(SpectrumKind::Jonswap, 1.25, 7.5);
  one.gamma = 1.0;
  const WaveSpectrum js1(one);
  for (double w : {0.5, 0.84, 1.5}) EXPECT_NEAR(js1.density(w) / pm.density(w), 1.0, 1e-4);
}

TEST(Spectrum, SampledComponentsCarryTheSpectrumsVariance) {
  for (SpectrumKind kind : {SpectrumKind::PiersonMoskowitz, SpectrumKind::Jonswap}) {
    IrregularSeaParams p;
    p.spectrum = sea(kind, 1.25, 7.5);
    p.components = 200;
    const WaveSpectrum s(p.spectrum);
    Rng rng(2024);
    const WaveField field(sample_components(s, p, rng, 9.81));
    ASSERT_EQ(field.components().size(), 200U);
    // The band [0.5, 4] w_p holds the spectrum's m0 less its tail above 4 w_p.
    const double band = integrate(s, 0.5 * s.peak_frequency(), 4.0 * s.peak_frequency(), 4000);
    EXPECT_NEAR(field.variance() / band, 1.0, 0.01);
    EXPECT_NEAR(band / s.zeroth_moment(), 0.995, 0.004);
    for (const WaveComponent& c : field.components()) {
      EXPECT_NEAR(c.wavenumber, c.omega * c.omega / 9.81, 1e-12);
      EXPECT_GE(c.phase, 0.0);
      EXPECT_LT(c.phase, 2.0 * kPi);
    }
  }
}

TEST(Spectrum, ElevationRecordHasTheSignificantHeight) {
  IrregularSeaParams p;
  p.spectrum = sea(SpectrumKind::Jonswap, 1.25, 7.5);
  p.components = 150;
  Rng rng(99);
  const WaveField field(sample_components(WaveSpectrum(p.spectrum), p, rng, 9.81));
  // 6 hours sampled at 1 s: the record's variance matches sum a_i^2 / 2 to sampling error.
  std::vector<double> zeta(21600);
  for (std::size_t i = 0; i < zeta.size(); ++i) zeta[i] = field.elevation(0.0, 0.0, static_cast<double>(i));
  const double var = testing::variance_of(zeta);
  EXPECT_NEAR(var / field.variance(), 1.0, 0.03);
  EXPECT_NEAR(4.0 * std::sqrt(var), 1.25, 0.03);
}

TEST(Spectrum, PhasesComeFromTheSeed) {
  IrregularSeaParams p;
  p.spectrum = sea(SpectrumKind::PiersonMoskowitz, 1.0, 8.0);
  const WaveSpectrum s(p.spectrum);
  Rng a(5), b(5), c(6);
  const auto ca = sample_components(s, p, a), cb = sample_components(s, p, b),
             cc = sample_components(s, p, c);
  int same_as_other_seed = 0;
  for (std::size_t i = 0; i < ca.size(); ++i) {
    EXPECT_EQ(ca[i].phase, cb[i].phase);
    EXPECT_EQ(ca[i].omega, cb[i].omega);
    same_as_other_seed += ca[i].phase == cc[i].phase;
  }
  EXPECT_EQ(same_as_other_seed, 0);
}

TEST(Spectrum, RejectsNonsense) {
  EXPECT_THROW(WaveSpectrum(sea(SpectrumKind::PiersonMoskowitz, 0.0, 7.0)), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum(sea(SpectrumKind::PiersonMoskowitz, 1.0, -1.0)), std::invalid_argument);
  SpectrumParams p = sea(SpectrumKind::Jonswap, 1.0, 7.0);
  p.gamma = 0.5;
  EXPECT_THROW(WaveSpectrum{p}, std::invalid_argument);
  EXPECT_THROW(spectrum_kind_from_name("bretschneider"), std::invalid_argument);
  EXPECT_EQ(spectrum_kind_from_name("jonswap"), SpectrumKind::Jonswap);
}

}  // namespace
}  // namespace divesim::world
