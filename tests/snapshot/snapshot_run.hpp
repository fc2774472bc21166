// One snapshot run of a shipped scenario: the real scenario file, physics and controller, with the run
// capped at kMaxSnapshotDuration so the suite stays inside its CI budget, and the telemetry thinned to
// what a golden file keeps.
#pragma once

#include <filesystem>

#include "scenario/scenario.hpp"
#include "telemetry/metrics.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::snapshot {

// Longer scenarios are simulated up to here only [s] (every shipped one is shorter today; see
// docs/snapshots.md for the budget).
inline constexpr double kMaxSnapshotDuration = 900.0;
// A golden keeps one sample per this much sim time [s], plus the last one.
inline constexpr double kGoldenSamplePeriod = 5.0;
// ...each value rounded to this many significant digits: far below every tolerance, and it halves the file.
inline constexpr int kGoldenDigits = 9;

// load_scenario, then the duration cap (a whole number of output periods, as the loader demands).
scenario::Scenario load_snapshot_scenario(const std::filesystem::path& file);

struct SnapshotRun {
  telemetry::Telemetry telemetry;  // every recorded sample
  telemetry::RunMetrics metrics;   // from the full telemetry, as `divesim run` computes them
};

// Simulates to the end; a run that stops early is returned as it is (its telemetry says complete: false).
SnapshotRun run_snapshot(const scenario::Scenario& scenario);

// The samples a golden keeps (every kGoldenSamplePeriod and the last), each value rounded to kGoldenDigits.
telemetry::Telemetry golden_telemetry(const telemetry::Telemetry& full, double output_rate_hz);

// v rounded to kGoldenDigits significant digits (NaN and infinities unchanged).
double round_for_golden(double v);

}  // namespace divesim::snapshot
