// A run's files, written the same way by every command that simulates (run, render, compare, sweep
// --run): DIR/telemetry.csv (the samples; marked complete: false with the reason when the run
// stopped early), DIR/scenario.toml (the resolved input, seed included, so the run can be repeated
// and replayed) and DIR/metrics.json (the closed-loop figures). Each file is written atomically, so
// a failure leaves no half-written file under its final name.
#pragma once

#include <filesystem>
#include <optional>

#include "scenario/scenario.hpp"
#include "telemetry/metrics.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::sim {

struct RunOutputPaths {
  std::filesystem::path telemetry, scenario, metrics;
};
RunOutputPaths run_output_paths(const std::filesystem::path& dir);

// Writes the three files into dir (which must exist) and returns the metrics written. final_window
// is the metrics' steady-state window [s] (compute_metrics' own default when not given).
telemetry::RunMetrics write_run_output(const std::filesystem::path& dir, const scenario::Scenario& scenario,
                                       const telemetry::Telemetry& telemetry,
                                       std::optional<double> final_window = std::nullopt);

}  // namespace divesim::sim
