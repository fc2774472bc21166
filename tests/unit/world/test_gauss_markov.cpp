// The first-order Gauss-Markov process has the stationary variance and correlation time of its
// parameters, whatever the step, because the discretisation is exact (docs/model.md §5).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stats.hpp"
#include "world/gauss_markov.hpp"

namespace divesim::world {
namespace {

using testing::autocorrelation;
using testing::mean_of;
using testing::variance_of;

struct Run {
  std::vector<double> x;
  double a;  // e^{-mu h}
};

Run long_run(const GaussMarkovParams& p, double h, std::size_t n, std::uint64_t seed) {
  GaussMarkov gm(p, Rng(seed));
  // Start at the mean; skip 20 correlation times so the record is stationary.
  const auto burn = static_cast<std::size_t>(20.0 / (p.mu * h)) + 1;
  for (std::size_t i = 0; i < burn; ++i) gm.step(h);
  Run r{std::vector<double>(n), std::exp(-p.mu * h)};
  for (double& v : r.x) {
    gm.step(h);
    v = gm.value();
  }
  return r;
}

// Bartlett's large-sample variance of the lag-k autocorrelation of an AR(1) with coefficient a.
double autocorrelation_sd(double a, double k, double n) {
  const double a2 = a * a, a2k = std::pow(a, 2.0 * k);
  return std::sqrt(((1.0 + a2) * (1.0 - a2k) / (1.0 - a2) - 2.0 * k * a2k) / n);
}

void expect_statistics(const GaussMarkovParams& p, double h, std::size_t n, std::uint64_t seed) {
  const Run r = long_run(p, h, n, seed);
  const double a = r.a, nn = static_cast<double>(n), s2 = p.sigma * p.sigma;
  // Standard errors of an AR(1) record: mean sigma sqrt((1+a)/((1-a) n)),
  // variance sigma^2 sqrt(2 (1+a^2) / ((1-a^2) n)).
  EXPECT_NEAR(mean_of(r.x), p.mean, 5.0 * p.sigma * std::sqrt((1.0 + a) / ((1.0 - a) * nn)));
  EXPECT_NEAR(variance_of(r.x), s2, 5.0 * s2 * std::sqrt(2.0 * (1.0 + a * a) / ((1.0 - a * a) * nn)));

  // Correlation e^{-mu t}: one step, and one correlation time (where it is e^{-1}).
  EXPECT_NEAR(autocorrelation(r.x, 1), a, 5.0 * autocorrelation_sd(a, 1.0, nn));
  const auto lag_tau = static_cast<std::size_t>(std::lround(1.0 / (p.mu * h)));
  const double rho_tau = std::exp(-p.mu * h * static_cast<double>(lag_tau));
  EXPECT_NEAR(autocorrelation(r.x, lag_tau), rho_tau,
              5.0 * autocorrelation_sd(a, static_cast<double>(lag_tau), nn));

  // The correlation time recovered from the lag-1 correlation, mu = -ln(rho_1) / h.
  const double rho1 = autocorrelation(r.x, 1);
  const double mu_hat = -std::log(rho1) / h;
  EXPECT_NEAR(mu_hat, p.mu, 5.0 * autocorrelation_sd(a, 1.0, nn) / (rho1 * h));
}

TEST(GaussMarkov, StationaryVarianceAndCorrelationTimeMatchParametersAtSmallStep) {
  GaussMarkovParams p;
  p.mean = 0.3;
  p.sigma = 0.05;
  p.mu = 0.05;  // 20 s correlation time
  expect_statistics(p, 0.5, 2'000'000, 1);
}

TEST(GaussMarkov, StatisticsDoNotDependOnTheStep) {
  GaussMarkovParams p;
  p.mean = -0.1;
  p.sigma = 0.02;
  p.mu = 0.02;
  expect_statistics(p, 5.0, 400'000, 2);  // mu h = 0.1: a coarse step, same statistics
}

TEST(GaussMarkov, WithoutNoiseRelaxesExactlyExponentially) {
  GaussMarkovParams p;
  p.mean = 0.2;
  p.mu = 0.03;
  p.initial = 1.0;
  for (double h : {0.01, 0.37, 4.0}) {
    GaussMarkov gm(p, Rng(0));
    double t = 0.0;
    for (int i = 0; i < 200; ++i) {
      gm.step(h);
      t += h;
      const double expected = 0.2 + 0.8 * std::exp(-0.03 * t);
      ASSERT_NEAR(gm.value(), expected, 1e-12) << "h = " << h << ", t = " << t;
      ASSERT_NEAR(gm.drift(), -0.03 * (expected - 0.2), 1e-13);
    }
  }
}

TEST(GaussMarkov, SaturationHoldsTheBounds) {
  GaussMarkovParams p;
  p.mean = 0.0;
  p.sigma = 1.0;
  p.mu = 0.1;
  p.lower = -0.5;
  p.upper = 0.8;
  GaussMarkov gm(p, Rng(3));
  int at_lower = 0, at_upper = 0;
  for (int i = 0; i < 20000; ++i) {
    gm.step(0.5);
    ASSERT_GE(gm.value(), -0.5);
    ASSERT_LE(gm.value(), 0.8);
    at_lower += gm.value() == -0.5;
    at_upper += gm.value() == 0.8;
  }
  // With sigma twice the bounds both are reached often; unsaturated it would leave them a third of the time.
  EXPECT_GT(at_lower, 1000);
  EXPECT_GT(at_upper, 1000);
}

TEST(GaussMarkov, ResetRepeatsTheSamePath) {
  GaussMarkovParams p;
  p.sigma = 0.1;
  p.mu = 0.05;
  GaussMarkov gm(p, Rng(11));
  std::vector<double> first;
  for (int i = 0; i < 50; ++i) {
    gm.step(0.1);
    first.push_back(gm.value());
  }
  gm.reset();
  for (int i = 0; i < 50; ++i) {
    gm.step(0.1);
    EXPECT_EQ(gm.value(), first[static_cast<std::size_t>(i)]);
  }
}

TEST(GaussMarkov, RejectsInvalidParameters) {
  GaussMarkovParams p;
  p.sigma = 0.1;
  p.mu = 0.0;
  EXPECT_THROW(GaussMarkov(p, Rng(0)), std::invalid_argument);
  p.mu = 0.1;
  p.sigma = -1.0;
  EXPECT_THROW(GaussMarkov(p, Rng(0)), std::invalid_argument);
  p.sigma = 0.1;
  p.lower = 1.0;
  p.upper = 0.0;
  EXPECT_THROW(GaussMarkov(p, Rng(0)), std::invalid_argument);
}

}  // namespace
}  // namespace divesim::world
