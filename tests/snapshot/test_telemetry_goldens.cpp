// Golden telemetry and metrics of every shipped scenario, and the determinism contract of the simulation:
// the same scenario and seed give byte-identical telemetry.csv and metrics.json (docs/snapshots.md).
#include <gtest/gtest.h>

#include <sstream>

#include "failure_report.hpp"
#include "metrics_table.hpp"
#include "scenario_params.hpp"
#include "snapshot_paths.hpp"
#include "snapshot_run.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "telemetry_diff.hpp"

namespace divesim::snapshot {
namespace {

std::string csv_text(const telemetry::Telemetry& telemetry) {
  std::ostringstream out;
  telemetry::write_telemetry_csv(telemetry, out);
  return out.str();
}

class ScenarioSnapshot : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(ScenarioSnapshot, TelemetryMatchesGolden) {
  const scenario::Scenario scenario = load_snapshot_scenario(GetParam());
  const auto golden = golden_dir(scenario.name) / "telemetry.csv";
  ASSERT_TRUE(std::filesystem::exists(golden)) << missing_golden(scenario.name, golden);

  const SnapshotRun run = run_snapshot(scenario);
  const telemetry::Telemetry actual = golden_telemetry(run.telemetry, scenario.physics.output_rate);
  const TelemetryDiff diff = compare_telemetry(telemetry::read_telemetry_csv(golden), actual);
  if (!diff.ok()) {
    ADD_FAILURE() << scenario.name << ": telemetry differs from its golden\n"
                  << diff.summary()
                  << keep_text_artifacts(scenario.name, "telemetry", ".csv", csv_text(actual), diff.csv(),
                                         golden)
                  << update_hint();
  }
}

TEST_P(ScenarioSnapshot, MetricsMatchGolden) {
  const scenario::Scenario scenario = load_snapshot_scenario(GetParam());
  const auto golden = golden_dir(scenario.name) / "metrics.csv";
  ASSERT_TRUE(std::filesystem::exists(golden)) << missing_golden(scenario.name, golden);

  const MetricsTable actual = metrics_table(run_snapshot(scenario).metrics);
  const MetricsDiff diff = compare_metrics(read_metrics_csv(golden), actual);
  if (!diff.ok()) {
    ADD_FAILURE() << scenario.name << ": metrics differ from their golden\n"
                  << diff.summary()
                  << keep_text_artifacts(scenario.name, "metrics", ".csv", metrics_csv(actual),
                                         diff.summary(), golden)
                  << update_hint();
  }
}

TEST_P(ScenarioSnapshot, SameScenarioAndSeedGiveByteIdenticalTelemetry) {
  // Two independent simulations in one process: any hidden state (a shared generator, a static cache, the
  // clock) would make the second run differ from the first.
  const scenario::Scenario scenario = load_snapshot_scenario(GetParam());
  const SnapshotRun first = run_snapshot(scenario);
  const SnapshotRun second = run_snapshot(scenario);
  ASSERT_GT(first.telemetry.samples.size(), 1U);
  EXPECT_EQ(csv_text(first.telemetry), csv_text(second.telemetry)) << scenario.name;
  EXPECT_EQ(telemetry::metrics_json(first.metrics), telemetry::metrics_json(second.metrics)) << scenario.name;
}

INSTANTIATE_TEST_SUITE_P(Shipped, ScenarioSnapshot, ::testing::ValuesIn(scenario_params()),
                         ScenarioParamName());
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ScenarioSnapshot);

}  // namespace
}  // namespace divesim::snapshot
