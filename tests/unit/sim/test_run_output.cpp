// The run's files as every command writes them: the three files, each readable back to what was
// written, metrics equal to compute_metrics of the same telemetry, and the sweep's window honoured.
#include <gtest/gtest.h>

#include "scenario/scenario_file.hpp"
#include "sim/run_output.hpp"
#include "sim/simulation.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

TEST(RunOutput, WritesTelemetryScenarioAndMetricsThatReadBack) {
  testing::TempDir dir;
  const scenario::Scenario s = scenario::load_scenario(testing::shipped_scenario("backstepping_3m"));
  Simulation simulation(s);
  ASSERT_EQ(simulation.run(), RunStatus::Finished);
  const telemetry::RunMetrics written = write_run_output(dir.path(), s, simulation.telemetry());
  const RunOutputPaths paths = run_output_paths(dir.path());
  EXPECT_EQ(paths.telemetry, dir.path() / "telemetry.csv");
  EXPECT_EQ(paths.scenario, dir.path() / "scenario.toml");
  EXPECT_EQ(paths.metrics, dir.path() / "metrics.json");

  const telemetry::Telemetry back = telemetry::read_telemetry_csv(paths.telemetry);
  ASSERT_EQ(back.samples.size(), simulation.telemetry().samples.size());
  EXPECT_EQ(back.samples.back().z, simulation.telemetry().samples.back().z);
  EXPECT_EQ(testing::read_file(paths.scenario), scenario::scenario_to_toml(s));
  EXPECT_EQ(scenario::load_scenario(paths.scenario).reference.depth.front().depth, 13.0);
  const double limit = s.actuators.limits.stern.angle_limit;
  EXPECT_EQ(testing::read_file(paths.metrics),
            telemetry::metrics_json(telemetry::compute_metrics(simulation.telemetry(), limit)));
  ASSERT_TRUE(written.depth);
  EXPECT_GT(written.depth->rise_time, 0.0);

  // A different steady-state window changes the steady error the metrics report.
  const telemetry::RunMetrics narrow = write_run_output(dir.path(), s, simulation.telemetry(), 1.0);
  EXPECT_EQ(testing::read_file(paths.metrics),
            telemetry::metrics_json(telemetry::compute_metrics(simulation.telemetry(), limit, 1.0)));
  EXPECT_NE(telemetry::metrics_json(narrow), telemetry::metrics_json(written));
}

}  // namespace
}  // namespace divesim::sim
