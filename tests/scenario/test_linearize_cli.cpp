// `divesim linearize` as a user runs it: the printed report and linearization.json for an INFANTE, a
// REMUS 100 and the thesis' printed plant, and bode.png when this build draws figures.
#include <gtest/gtest.h>

#include <regex>
#include <vector>

#include "common/number_format.hpp"
#include "support/cli_run.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

using Result = testing::CliResult;

Result divesim(const testing::TempDir& dir, const std::vector<std::string>& args) {
  return testing::run_cli(DIVESIM_EXE, dir, args);
}

// The numbers of the first JSON array after `"key": [` that follows `after` in text.
std::vector<double> array_after(const std::string& text, const std::string& after, const std::string& key) {
  const std::size_t start = text.find(after);
  if (start == std::string::npos) return {};
  const std::size_t open = text.find("\"" + key + "\": [", start);
  if (open == std::string::npos) return {};
  const std::size_t close = text.find(']', open);
  const std::string body = text.substr(open, close - open);
  std::vector<double> out;
  static const std::regex number(R"((-?[0-9][0-9.eE+-]*))");
  const std::string values = body.substr(body.find('[') + 1);
  for (std::sregex_iterator it(values.begin(), values.end(), number), end; it != end; ++it)
    out.push_back(*common::parse_number(it->str()));
  return out;
}

// The number after `"key": ` following `after`; NaN for null or a missing key.
double number_after(const std::string& text, const std::string& after, const std::string& key) {
  const std::size_t start = text.find(after);
  if (start == std::string::npos) return common::kNaN;
  const std::size_t at = text.find("\"" + key + "\": ", start);
  if (at == std::string::npos) return common::kNaN;
  const std::size_t from = at + key.size() + 4;
  const std::size_t to = text.find_first_of(",\n}", from);
  return common::parse_number(text.substr(from, to - from)).value_or(common::kNaN);
}

// Eq. 3.6's numerator as printed: written and read back exactly.
const std::vector<double> kThesisNumerator = {-197.84, -86.6653};

TEST(LinearizeCli, InfanteAtHalfAMetrePerSecondGivesModelDocAndThesisSideBySide) {
  testing::TempDir dir;
  const auto out = dir / "lin";
  const Result r = divesim(dir, {"linearize", "fuzzy_mrac_10m", "-o", out.string(), "--no-figure"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = testing::read_file(out / "linearization.json");
  EXPECT_FALSE(std::filesystem::exists(out / "bode.png"));
  EXPECT_NE(json.find("\"bode_png\": null"), std::string::npos);
  EXPECT_NEAR(number_after(json, "\"trim\"", "thrust_N"), 8.85, 1e-6);
  EXPECT_NEAR(number_after(json, "\"trim\"", "stern_rad"), 0.0, 1e-9);
  EXPECT_NE(json.find("\"converged\": true"), std::string::npos);
  // model.md §1.5, full structure: (−0.05235 s − 0.04714)/(s³ + 2.8053 s² + 1.3750 s + 0.13715).
  const auto num = array_after(json, "\"stern_to_pitch\"", "numerator");
  const auto den = array_after(json, "\"stern_to_pitch\"", "denominator");
  ASSERT_EQ(num.size(), 2u);
  ASSERT_EQ(den.size(), 4u);
  EXPECT_NEAR(num[0], -0.05235, 5e-5);
  EXPECT_NEAR(num[1], -0.04714, 5e-5);
  EXPECT_NEAR(den[1], 2.8053, 3e-4);
  EXPECT_NEAR(den[2], 1.3750, 1e-4);
  EXPECT_NEAR(den[3], 0.13715, 1e-4);
  // Depth has the integrator; the rudder's yaw rate a finite negative DC gain (turn to port).
  EXPECT_EQ(number_after(json, "\"stern_to_depth\"", "integrators"), 1.0);
  EXPECT_LT(number_after(json, "\"rudder_to_yaw_rate\"", "dc_gain"), 0.0);
  // Side by side: the thesis' eq. 3.6 as printed, (−197.84 s − 86.6653)/(s (s + 0.4996)(s + 1.79664)).
  EXPECT_EQ(array_after(json, "\"thesis_eq_3_6\"", "numerator"), kThesisNumerator);
  const auto thesis_den = array_after(json, "\"thesis_eq_3_6\"", "denominator");
  ASSERT_EQ(thesis_den.size(), 4u);
  EXPECT_NEAR(thesis_den[1], 0.4996 + 1.79664, 1e-12);
  EXPECT_NEAR(thesis_den[2], 0.4996 * 1.79664, 1e-12);
  EXPECT_EQ(thesis_den[3], 0.0);
  EXPECT_NE(r.out.find("force model (docs/model.md §1.5)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-197.84 s - 86.6653"), std::string::npos) << r.out;
  // fuzzy_mrac is not linear: no loops, and a note that says so.
  EXPECT_NE(json.find("\"loops\": [\n  ]"), std::string::npos);
  EXPECT_NE(json.find("is not linear"), std::string::npos);
}

TEST(LinearizeCli, ThesisPlantScenarioIsEquationThreeSixItself) {
  testing::TempDir dir;
  const auto out = dir / "lin";
  const Result r =
      divesim(dir, {"linearize", "mrac_pitch_0p5rad_thesis_tf", "-o", out.string(), "--no-figure"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = testing::read_file(out / "linearization.json");
  EXPECT_EQ(array_after(json, "\"stern_to_pitch\"", "numerator"), kThesisNumerator);
  // z_dot = −u sin θ: z/δs = −U θ/δs at U = 0.5.
  const auto depth = array_after(json, "\"stern_to_depth\"", "numerator");
  ASSERT_EQ(depth.size(), 2u);
  EXPECT_DOUBLE_EQ(depth[0], 98.92);
  EXPECT_EQ(json.find("rudder_to_yaw_rate"), std::string::npos);  // the plant ignores the rudder
  EXPECT_NE(json.find("\"thesis_comparison\": {"), std::string::npos);
}

TEST(LinearizeCli, RemusPidTrimsThePropellerAndGivesBothLoopsMargins) {
  testing::TempDir dir;
  const auto out = dir / "lin";
#ifdef DIVESIM_TEST_RENDER
  const Result r = divesim(dir, {"linearize", "remus_pid_10m", "-o", out.string()});
#else
  const Result r = divesim(dir, {"linearize", "remus_pid_10m", "-o", out.string(), "--no-figure"});
#endif
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = testing::read_file(out / "linearization.json");
  // The propeller in rpm, near the speed hold's feed-forward 601 rpm/(m/s) x 1.5 m/s = 902 rpm.
  const double rpm = number_after(json, "\"trim\"", "propeller_rpm");
  EXPECT_NEAR(rpm, 902.0, 10.0);
  EXPECT_EQ(json.find("thrust_N"), std::string::npos);
  EXPECT_NE(json.find("\"converged\": true"), std::string::npos);
  EXPECT_EQ(json.find("thesis_eq_3_6"), std::string::npos);  // not an INFANTE
  // Stern -> pitch: positive stern dives (negative gain), poles stable.
  EXPECT_LT(number_after(json, "\"stern_to_pitch\"", "dc_gain"), 0.0);
  // pid: the pitch loop and the depth loop over it, both with a positive phase margin.
  EXPECT_NE(json.find("\"name\": \"pitch\""), std::string::npos);
  EXPECT_NE(json.find("\"name\": \"depth\""), std::string::npos);
  const double pm_pitch = number_after(json, "\"name\": \"pitch\"", "phase_margin_deg");
  const double pm_depth = number_after(json, "\"name\": \"depth\"", "phase_margin_deg");
  EXPECT_GT(pm_pitch, 30.0);
  EXPECT_LT(pm_pitch, 180.0);
  EXPECT_GT(pm_depth, 30.0);
  EXPECT_GT(number_after(json, "\"name\": \"depth\"", "gain_crossover_rad_s"), 0.0);
  EXPECT_NE(r.out.find("phase margin"), std::string::npos);
#ifdef DIVESIM_TEST_RENDER
  EXPECT_NE(json.find("\"bode_png\": \"bode.png\""), std::string::npos);
  EXPECT_GT(std::filesystem::file_size(out / "bode.png"), 10000u);
#endif
}

}  // namespace
}  // namespace divesim
