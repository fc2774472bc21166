// The deterministic transforms every noise source uses: right moments, reproducible, independent
// child streams.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stats.hpp"
#include "world/random.hpp"

namespace divesim::world {
namespace {

using testing::mean_of;
using testing::variance_of;

constexpr int kDraws = 400000;

TEST(Random, Uniform01StaysInsideTheOpenIntervalWithUniformMoments) {
  Rng rng(42);
  std::vector<double> u(kDraws);
  for (double& v : u) {
    v = uniform01(rng);
    ASSERT_GT(v, 0.0);
    ASSERT_LT(v, 1.0);
  }
  const double n = kDraws;
  // Mean 1/2 with standard error sqrt(1/12 / n); variance 1/12 with standard error sqrt(1/180 / n).
  EXPECT_NEAR(mean_of(u), 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(variance_of(u), 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / n));
}

TEST(Random, StandardNormalHasUnitVarianceAndGaussianShape) {
  Rng rng(7);
  std::vector<double> z(kDraws);
  for (double& v : z) v = standard_normal(rng);
  const double n = kDraws;
  EXPECT_NEAR(mean_of(z), 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(variance_of(z), 1.0, 5.0 * std::sqrt(2.0 / n));
  double m4 = 0.0;
  int within_one = 0;
  for (double v : z) {
    m4 += v * v * v * v;
    within_one += std::abs(v) <= 1.0 ? 1 : 0;
  }
  m4 /= n;
  EXPECT_NEAR(m4, 3.0, 5.0 * std::sqrt(96.0 / n));   // var(z^4) = 105 - 9 = 96
  const double p1 = std::erf(1.0 / std::sqrt(2.0));  // 0.6827
  EXPECT_NEAR(within_one / n, p1, 5.0 * std::sqrt(p1 * (1.0 - p1) / n));
}

TEST(Random, SameSeedSameSequence) {
  Rng a(123), b(123), c(124);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double va = standard_normal(a);
    EXPECT_EQ(va, standard_normal(b));
    differs = differs || va != standard_normal(c);
  }
  EXPECT_TRUE(differs);
}

TEST(Random, DerivedStreamsAreReproducibleAndDistinct) {
  Rng p1(9), p2(9);
  Rng a1 = derive_stream(p1), b1 = derive_stream(p1);
  Rng a2 = derive_stream(p2), b2 = derive_stream(p2);
  for (int i = 0; i < 10; ++i) {
    const auto x = a1();
    EXPECT_EQ(x, a2());
    EXPECT_EQ(b1(), b2());
  }
  // Two children of the same parent start differently, and differ from the parent's own output.
  Rng p3(9);
  Rng c1 = derive_stream(p3), c2 = derive_stream(p3);
  int equal = 0;
  for (int i = 0; i < 100; ++i) {
    const auto v1 = c1(), v2 = c2(), v3 = p3();
    equal += (v1 == v2) + (v1 == v3) + (v2 == v3);
  }
  EXPECT_EQ(equal, 0);
}

}  // namespace
}  // namespace divesim::world
