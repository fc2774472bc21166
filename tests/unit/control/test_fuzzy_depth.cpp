// The Mamdani depth controller against model.md §3b: Table 3.2 at the set centres, symmetry,
// monotonicity, the near-identity static map, the centroid quadrature residual, and the signals.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numeric>

#include "common/paths.hpp"
#include "common/text_file.hpp"
#include "control/fuzzy_depth.hpp"
#include "dive_plane_rig.hpp"

namespace divesim::control {
namespace {

constexpr std::array<double, 7> kCentres{-1.0, -2.0 / 3, -1.0 / 3, 0.0, 1.0 / 3, 2.0 / 3, 1.0};
const std::array<std::string, 7> kTerms{"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};

FuzzyDepth make() {
  return FuzzyDepth(common::data_path(FuzzyDepth::kDefaultRuleBase));
}

// Independent reference: the rule base of model.md §3b written out by hand, defuzzified by the
// trapezoid rule on 20 001 points (exact to ~1e-8 for these piecewise-linear shapes).
double trapezoid(double x, double a, double b, double c, double d) {
  if (x < a || x > d) return 0.0;
  if (x < b) return (x - a) / (b - a);
  if (x <= c) return 1.0;
  return (d - x) / (d - c);
}
double input_membership(int i, double x) {
  const double c = kCentres[static_cast<std::size_t>(i)];
  if (i == 0 && x <= c) return 1.0;  // shoulders
  if (i == 6 && x >= c) return 1.0;
  return trapezoid(x, c - 1.0 / 3, c - 1.0 / 12, c + 1.0 / 12, c + 1.0 / 3);
}
double reference_output(double e, double r) {
  std::array<double, 7> act{};
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      const auto k = static_cast<std::size_t>(std::clamp(i + j - 3, 0, 6));
      act[k] = std::max(act[k], std::min(input_membership(i, e), input_membership(j, r)));
    }
  const int n = 20001;
  double num = 0, den = 0;
  for (int s = 0; s < n; ++s) {
    const double x = -4.0 / 3 + 8.0 / 3 * s / (n - 1);
    double mu = 0;
    for (std::size_t k = 0; k < 7; ++k) {
      const double c = kCentres[k];
      mu = std::max(mu, std::min(act[k], trapezoid(x, c - 1.0 / 3, c - 1.0 / 12, c + 1.0 / 12, c + 1.0 / 3)));
    }
    const double weight = (s == 0 || s == n - 1) ? 0.5 : 1.0;
    num += weight * mu * x;
    den += weight * mu;
  }
  return num / den;
}

TEST(FuzzyDepth, ReproducesTable32AtAllFortyNineSetCentres) {
  FuzzyDepth f = make();
  ASSERT_EQ(f.rule_count(), 49u);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      const double y =
          f.evaluate(kCentres[static_cast<std::size_t>(i)], kCentres[static_cast<std::size_t>(j)]);
      const auto k = static_cast<std::size_t>(std::clamp(i + j - 3, 0, 6));
      // Only rule (i, j) fires, with strength 1; its output set is symmetric about its centre.
      EXPECT_NEAR(y, kCentres[k], 2e-4)
          << kTerms[static_cast<std::size_t>(i)] << "," << kTerms[static_cast<std::size_t>(j)];
      const auto& fire = f.firing_strengths();
      EXPECT_NEAR(fire[static_cast<std::size_t>(7 * i + j)], 1.0, 1e-9);
      // The FLL stores the vertices with 9 decimals, so neighbours fire at ~1e-8, not exactly 0.
      EXPECT_NEAR(std::accumulate(fire.begin(), fire.end(), 0.0), 1.0, 1e-7);
    }
}

TEST(FuzzyDepth, IsOddAndMonotoneInBothInputs) {
  // Odd exactly. Monotone exactly wherever |e + edot| < 0.9; where the table saturates (i + j - 3
  // clipped to PB, |e + edot| near 1) max aggregation of several rules with the same consequent
  // makes the exact min/max/centroid map dip by up to 0.0146 (the hand-written reference above
  // shows the same dips, so they belong to the rule base, not to fuzzylite).
  FuzzyDepth f = make();
  constexpr std::size_t n = 41;
  const auto grid = [](std::size_t i) { return -1.0 + 2.0 * static_cast<double>(i) / (n - 1); };
  std::vector<std::vector<double>> y(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) y[i][j] = f.evaluate(grid(i), grid(j));
  double worst_dip = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      EXPECT_NEAR(y[i][j], -y[n - 1 - i][n - 1 - j], 1e-9);
      const bool interior = std::abs(grid(i) + grid(j)) < 0.9;
      if (i > 0) {
        const bool strict = interior && std::abs(grid(i - 1) + grid(j)) < 0.9;
        EXPECT_GE(y[i][j], y[i - 1][j] - (strict ? 1e-9 : 0.015)) << grid(i) << "," << grid(j);
        worst_dip = std::max(worst_dip, y[i - 1][j] - y[i][j]);
      }
      if (j > 0) {
        const bool strict = interior && std::abs(grid(i) + grid(j - 1)) < 0.9;
        EXPECT_GE(y[i][j], y[i][j - 1] - (strict ? 1e-9 : 0.015)) << grid(i) << "," << grid(j);
      }
    }
  EXPECT_GT(worst_dip, 0.01);                             // the dips are real (and documented above)
  EXPECT_GT(y[n - 1][n / 2], 0.99);                       // the output reaches the ends of its range
  EXPECT_GT(y[n / 2 + 4][n / 2], y[n / 2][n / 2] + 0.1);  // and it does depend on the error
}

TEST(FuzzyDepth, StaticMapAlongTheErrorAxisIsTheIdentity) {
  // model.md: y(e, 0) = e; the exact Mamdani map deviates by at most 0.0157 between set centres.
  FuzzyDepth f = make();
  double worst = 0;
  for (int i = -100; i <= 100; ++i) {
    const double e = i / 100.0;
    worst = std::max(worst, std::abs(f.evaluate(e, 0.0) - e));
  }
  EXPECT_LT(worst, 0.016);
  EXPECT_GT(worst, 0.005);  // it is a fuzzy map, not a hidden linear law
}

TEST(FuzzyDepth, MidpointCentroidResidualAt200SamplesIsBelow1point2e4) {
  // fuzzylite's Centroid(N) is the midpoint rule; at the shipped N = 200 its worst error on this
  // rule base is 1.1e-4 in y, i.e. 0.0009 deg of pitch command at Theta = 8 deg.
  FuzzyDepth f = make();
  ASSERT_EQ(f.get("centroid_resolution"), 200.0);
  double worst = 0;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      const double e = i / 10.0, r = j / 10.0;
      worst = std::max(worst, std::abs(f.evaluate(e, r) - reference_output(e, r)));
    }
  EXPECT_LT(worst, 1.2e-4);
  f.set("centroid_resolution", 1000);
  double fine = 0;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      const double e = i / 10.0, r = j / 10.0;
      fine = std::max(fine, std::abs(f.evaluate(e, r) - reference_output(e, r)));
    }
  EXPECT_LT(fine, 1e-5);  // the residual is quadrature, not a modelling difference
}

TEST(FuzzyDepth, SignConventionGoDeeperMeansNoseDown) {
  FuzzyDepth f = make();
  Measurement m;
  m.z = 0.0;
  Reference ref;
  ref.z = 10.0;  // e_z = +10 m: go deeper
  const Output out = f.update(m, ref, {}, 0.02);
  EXPECT_NEAR(out.theta_cmd, -8.0 * testing::kDeg, 1e-3 * testing::kDeg);  // saturated input -> -Theta
  ref.z = -1.0;  // 1 m below the reference -> climb, nose up
  EXPECT_GT(f.update(m, ref, {}, 0.02).theta_cmd, 0.0);
}

TEST(FuzzyDepth, ExportsEveryRuleAndOutputTermByName) {
  FuzzyDepth f = make();
  const auto s = f.signals();
  ASSERT_EQ(s.size(), 5u + 7u + 49u);
  EXPECT_EQ(s[5].name, "act_NB");
  EXPECT_EQ(s[11].name, "act_PB");
  EXPECT_EQ(s[12].name, "fire_NB_NB");
  EXPECT_EQ(s.back().name, "fire_PB_PB");
  f.evaluate(1.0 / 6, 0.0);  // half way between ZO and PS on the error axis
  std::vector<double> v(s.size());
  f.signal_values(v);
  const auto at = [&](const std::string& n) {
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i].name == n) return v[i];
    return -1.0;
  };
  EXPECT_NEAR(at("fire_ZO_ZO"), 2.0 / 3, 1e-6);
  EXPECT_NEAR(at("fire_PS_ZO"), 2.0 / 3, 1e-6);
  EXPECT_NEAR(at("act_ZO"), 2.0 / 3, 1e-6);
  EXPECT_NEAR(at("act_PS"), 2.0 / 3, 1e-6);
  EXPECT_NEAR(at("act_PB"), 0.0, 1e-12);
  EXPECT_NEAR(at("y"), 1.0 / 6, 2e-4);
  EXPECT_TRUE(at("dominant_rule") == 25.0 || at("dominant_rule") == 32.0);  // ZO,ZO or PS,ZO
}

// The fast evaluator must be fuzzylite's answer exactly: output, every rule's firing strength and every
// term's aggregated activation, on a grid that crosses every set boundary and the clipping edges, at the
// shipped resolution and at an odd one set through the parameter.
TEST(FuzzyDepth, FastInferenceIsBitForBitFuzzylite) {
  FuzzyDepth f = make();
  ASSERT_TRUE(f.uses_fast_inference()) << f.fast_inference_refusal();
  const std::size_t n_signals = f.signals().size();
  std::vector<double> fast(n_signals), reference(n_signals);
  for (const double resolution : {200.0, 37.0}) {
    f.set("centroid_resolution", resolution);
    int compared = 0;
    for (int i = 0; i <= 132; ++i)
      for (int j = 0; j <= 132; ++j) {
        const double e = -1.1 + 2.2 * i / 132.0, r = -1.1 + 2.2 * j / 132.0;
        const double y_fast = f.evaluate(e, r);
        f.signal_values(fast);
        const double y_ref = f.evaluate_with_fuzzylite(e, r);
        f.signal_values(reference);
        ASSERT_EQ(y_fast, y_ref) << "e=" << e << " r=" << r << " resolution " << resolution;
        for (std::size_t k = 0; k < n_signals; ++k)
          ASSERT_EQ(fast[k], reference[k]) << f.signals()[k].name << " at e=" << e << " r=" << r;
        ++compared;
      }
    EXPECT_EQ(compared, 133 * 133);
  }
}

// A rule base outside the fast path's form (product implication) is evaluated by fuzzylite itself,
// and really with the product: the result differs from the min-implication map.
TEST(FuzzyDepth, OtherOperatorsFallBackToFuzzylite) {
  std::string text = common::read_text_file(common::data_path(FuzzyDepth::kDefaultRuleBase));
  const std::string from = "implication: Minimum";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "implication: AlgebraicProduct");
  const auto path = std::filesystem::path(DIVESIM_BINARY_DIR) / "product_implication.fll";
  std::ofstream(path) << text;

  FuzzyDepth product(path);
  EXPECT_FALSE(product.uses_fast_inference());
  EXPECT_NE(product.fast_inference_refusal().find("implication"), std::string::npos)
      << product.fast_inference_refusal();
  FuzzyDepth minimum = make();
  const double y_product = product.evaluate(0.23, -0.41);
  EXPECT_EQ(y_product, product.evaluate_with_fuzzylite(0.23, -0.41));
  EXPECT_GT(std::abs(y_product - minimum.evaluate(0.23, -0.41)), 1e-4);
}

TEST(FuzzyDepth, RejectsARuleBaseWithoutTheExpectedVariables) {
  const auto path = std::filesystem::path(DIVESIM_BINARY_DIR) / "bad_rule_base.fll";
  {
    std::ofstream out(path);
    out << "Engine: bad\nInputVariable: x\n  range: -1 1\n  term: A Triangle -1 0 1\n"
           "OutputVariable: pitch_command\n  range: -1 1\n  defuzzifier: Centroid 100\n"
           "  aggregation: Maximum\n  term: A Triangle -1 0 1\n"
           "RuleBlock:\n  conjunction: Minimum\n  implication: Minimum\n  activation: General\n"
           "  rule: if x is A then pitch_command is A\n";
  }
  try {
    FuzzyDepth f(path);
    FAIL() << "accepted a rule base without depth_error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("depth_error"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad_rule_base.fll"), std::string::npos) << e.what();
  }
  const auto missing = std::filesystem::path(DIVESIM_BINARY_DIR) / "missing.fll";
  try {
    FuzzyDepth f(missing);
    FAIL() << "accepted a rule base that does not exist";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "fuzzy rule base: " + missing.string() + ": cannot open: No such file or directory");
  }
}

}  // namespace
}  // namespace divesim::control
