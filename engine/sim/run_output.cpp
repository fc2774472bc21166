#include "sim/run_output.hpp"

#include "common/atomic_file.hpp"
#include "scenario/scenario_file.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::sim {

RunOutputPaths run_output_paths(const std::filesystem::path& dir) {
  return {dir / "telemetry.csv", dir / "scenario.toml", dir / "metrics.json"};
}

telemetry::RunMetrics write_run_output(const std::filesystem::path& dir, const scenario::Scenario& scenario,
                                       const telemetry::Telemetry& telemetry,
                                       std::optional<double> final_window) {
  const RunOutputPaths paths = run_output_paths(dir);
  telemetry::write_telemetry_csv(telemetry, paths.telemetry);
  common::write_atomically(paths.scenario, scenario::scenario_to_toml(scenario));
  const double stern_limit = scenario.actuators.limits.stern.angle_limit;
  const telemetry::RunMetrics metrics =
      final_window ? telemetry::compute_metrics(telemetry, stern_limit, *final_window)
                   : telemetry::compute_metrics(telemetry, stern_limit);
  common::write_atomically(paths.metrics, telemetry::metrics_json(metrics));
  return metrics;
}

}  // namespace divesim::sim
