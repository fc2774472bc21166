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

// One test per scenario simulates it twice, independently, in one process: the first run is compared
// with the golden telemetry and metrics, the second with the first byte for byte (any hidden state, a
// shared generator, a static cache or the clock, would make it differ). Each check reports on its own.
TEST_P(ScenarioSnapshot, MatchesGoldensAndRerunsByteIdentically) {
  const scenario::Scenario scenario = load_snapshot_scenario(GetParam());
  const auto golden_csv = golden_dir(scenario.name) / "telemetry.csv";
  const auto golden_metrics = golden_dir(scenario.name) / "metrics.csv";
  ASSERT_TRUE(std::filesystem::exists(golden_csv)) << missing_golden(scenario.name, golden_csv);
  ASSERT_TRUE(std::filesystem::exists(golden_metrics)) << missing_golden(scenario.name, golden_metrics);

  const SnapshotRun first = run_snapshot(scenario);
  const SnapshotRun second = run_snapshot(scenario);

  const telemetry::Telemetry actual = golden_telemetry(first.telemetry, scenario.physics.output_rate);
  const TelemetryDiff telemetry_diff = compare_telemetry(telemetry::read_telemetry_csv(golden_csv), actual);
  if (!telemetry_diff.ok()) {
    ADD_FAILURE() << scenario.name << ": telemetry differs from its golden\n"
                  << telemetry_diff.summary()
                  << keep_text_artifacts(scenario.name, "telemetry", ".csv", csv_text(actual),
                                         telemetry_diff.csv(), golden_csv)
                  << update_hint();
  }

  const MetricsTable metrics = metrics_table(first.metrics);
  const MetricsDiff metrics_diff = compare_metrics(read_metrics_csv(golden_metrics), metrics);
  if (!metrics_diff.ok()) {
    ADD_FAILURE() << scenario.name << ": metrics differ from their golden\n"
                  << metrics_diff.summary()
                  << keep_text_artifacts(scenario.name, "metrics", ".csv", metrics_csv(metrics),
                                         metrics_diff.summary(), golden_metrics)
                  << update_hint();
  }

  ASSERT_GT(first.telemetry.samples.size(), 1U);
  EXPECT_EQ(csv_text(first.telemetry), csv_text(second.telemetry))
      << scenario.name << ": a second run of the same scenario and seed gives other telemetry";
  EXPECT_EQ(telemetry::metrics_json(first.metrics), telemetry::metrics_json(second.metrics))
      << scenario.name << ": a second run of the same scenario and seed gives other metrics";
}

INSTANTIATE_TEST_SUITE_P(Shipped, ScenarioSnapshot, ::testing::ValuesIn(scenario_params()),
                         ScenarioParamName());
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ScenarioSnapshot);

}  // namespace
}  // namespace divesim::snapshot
