// Sweep files: what a definition expands to, the seeds of its runs, the plan written beside the
// results, and error messages that point into the sweep file.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "common/input_error.hpp"
#include "scenario/scenario_file.hpp"
#include "sweep/plan.hpp"
#include "sweep/sweep_test_support.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

using testing::small_sweep;
using testing::sweep_data;

std::string all_messages(const common::InputError& e) {
  std::string text;
  for (const auto& m : e.messages()) text += m + "\n";
  return text;
}

// The small sweep's text with one substitution, parsed as if it lived beside small_base.toml.
std::string error_of(const std::string& from, const std::string& to, const std::string& extra = "") {
  std::string body = testing::read_file(sweep_data("small_sweep.toml"));
  const auto at = body.find(from);
  if (at == std::string::npos) return "substitution not found: " + from;
  body.replace(at, from.size(), to);
  body += extra;
  try {
    sweep::parse_sweep(body, "bad_sweep.toml", sweep_data(""));
  } catch (const common::InputError& e) {
    return all_messages(e);
  }
  return "no error";
}

TEST(SweepDefinition, ExpandsTheAxesIntoCasesInControllerMajorOrder) {
  const sweep::SweepDefinition& def = small_sweep();
  ASSERT_EQ(def.cases.size(), 4u);
  EXPECT_EQ(def.run_count(), 12);
  EXPECT_EQ(def.cases[0].id, "pid__dive3m__calm");
  EXPECT_EQ(def.cases[1].id, "pid__dive3m__all");
  EXPECT_EQ(def.cases[2].id, "bs__dive3m__calm");
  EXPECT_EQ(def.cases[3].id, "bs__dive3m__all");
  // The label names the case; the controller is the registry's.
  EXPECT_EQ(def.cases[2].scenario.control->controller, "backstepping");
  // The disturbance's sections replace the base scenario's; "calm" has none.
  EXPECT_TRUE(def.cases[0].scenario.environment.still_water());
  EXPECT_FALSE(def.cases[0].scenario.sensors.sensors.has_value());
  EXPECT_FALSE(def.cases[1].scenario.environment.still_water());
  EXPECT_EQ(def.cases[1].scenario.environment.physics_steps_per_wave_update, 10);  // 50 Hz / 5 Hz
  ASSERT_TRUE(def.cases[1].scenario.sensors.sensors.has_value());
  EXPECT_EQ(def.cases[1].scenario.sensors.estimator.kind, world::EstimatorKind::Complementary);
  // The sweep's [uncertainty] reaches every case.
  for (const sweep::SweepCase& c : def.cases) EXPECT_EQ(c.scenario.uncertainty.spec.perturbations.size(), 2u);
  EXPECT_EQ(def.perturbed, (std::vector<std::string>{"hydro.M_uq", "delta_weight"}));
}

TEST(SweepDefinition, EveryCaseIsAScenarioThatLoadsBackToItself) {
  for (const sweep::SweepCase& c : small_sweep().cases) {
    scenario::Scenario again = scenario::parse_scenario(c.scenario_toml, c.id, sweep_data(""));
    again.source = c.scenario.source;  // the provenance line names what was loaded
    EXPECT_EQ(scenario::scenario_to_toml(again), c.scenario_toml) << c.id;
  }
}

TEST(SweepDefinition, RunSeedsDependOnTheSweepSeedAndTheSampleOnly) {
  const sweep::SweepDefinition& def = small_sweep();
  std::set<std::uint64_t> seeds;
  for (std::int64_t s = 0; s < def.samples; ++s) {
    const std::uint64_t seed = sweep::sample_seed(def.seed, s);
    EXPECT_LT(seed, std::uint64_t{1} << 63) << "a scenario file's seed is a signed 64-bit integer";
    seeds.insert(seed);
    EXPECT_NE(seed, sweep::sample_seed(def.seed + 1, s));
  }
  EXPECT_EQ(seeds.size(), 3u);
  // Same sample, any case: the same seed (the controllers meet the same plants and seas).
  for (std::int64_t i = 0; i < def.run_count(); ++i)
    EXPECT_EQ(sweep::run_scenario(def, i).seed, sweep::sample_seed(def.seed, i % def.samples)) << "run " << i;
  EXPECT_THROW(sweep::run_scenario(def, def.run_count()), std::out_of_range);
}

TEST(SweepDefinition, ThePlanReadsBackToTheSameText) {
  const sweep::SweepPlan plan = sweep::plan_of(small_sweep());
  const std::string text = sweep::plan_toml(plan);
  const sweep::SweepPlan again = sweep::parse_plan(text, "plan.toml");
  EXPECT_EQ(sweep::plan_toml(again), text);
  EXPECT_EQ(again.case_id(3), "bs__dive3m__all");
  EXPECT_EQ(again.envelope_times(0).size(), 121u);  // 0..120 s at 1 Hz
  ASSERT_EQ(again.depth_points.size(), 1u);
  EXPECT_EQ(again.start_depths[0], 5.0);
}

TEST(SweepDefinition, ErrorsPointIntoTheSweepFile) {
  const std::string unknown = error_of("controller = \"backstepping\"", "controller = \"backsteping\"");
  EXPECT_NE(unknown.find("bad_sweep.toml:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'backstepping'"), std::string::npos) << unknown;

  const std::string twice = error_of("label = \"bs\"", "label = \"pid\"");
  EXPECT_NE(twice.find("\"pid\" is used twice"), std::string::npos) << twice;

  const std::string bad_label = error_of("label = \"bs\"", "label = \"b s\"");
  EXPECT_NE(bad_label.find("letters, digits"), std::string::npos) << bad_label;

  const std::string comparison = error_of("better = \"bs\"", "better = \"bsx\"");
  EXPECT_NE(comparison.find("expected one of the [[controller]] labels"), std::string::npos) << comparison;

  const std::string rate = error_of("envelope_rate_hz = 1", "envelope_rate_hz = 3");
  EXPECT_NE(rate.find("integer divisor of the base scenario's output_rate_hz"), std::string::npos) << rate;

  const std::string base = error_of("scenario = \"small_base.toml\"", "scenario = \"nowhere.toml\"");
  EXPECT_NE(base.find("nowhere.toml"), std::string::npos) << base;

  const std::string typo = error_of("samples = 3", "sample = 3");
  EXPECT_NE(typo.find("did you mean 'samples'"), std::string::npos) << typo;
}

// A disturbance whose sections parse but do not make a valid scenario with the base's rates: the
// message names the case.
TEST(SweepDefinition, ACaseThatIsNoValidScenarioIsNamed) {
  const std::string message =
      error_of("kind = \"complementary\"",
               "kind = \"complementary\"\n[disturbance.estimator.depth]\ncrossover_rad_s = 5");
  EXPECT_NE(message.find("case pid__dive3m__all does not make a valid scenario"), std::string::npos)
      << message;
  EXPECT_NE(message.find("crossover * control period <= 0.2"), std::string::npos) << message;
}

}  // namespace
}  // namespace divesim::sim
