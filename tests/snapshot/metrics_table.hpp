// The run's figures of merit (sim::RunMetrics) as a flat, named table, the golden metrics.csv format
// ("metric,value" rows, numbers in shortest round-trip form, nan for a figure never reached), and its
// comparison with per-metric tolerances (tolerance.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "telemetry/metrics.hpp"

namespace divesim::snapshot {

using MetricsTable = std::vector<std::pair<std::string, double>>;  // in a fixed order

// Step-response figures appear as depth_* (or pitch_*) only when the run tracked that reference.
MetricsTable metrics_table(const telemetry::RunMetrics& metrics);

std::string metrics_csv(const MetricsTable& table);
// Throws std::runtime_error naming file and line for anything metrics_csv would not have written.
MetricsTable read_metrics_csv(const std::filesystem::path& file);

struct MetricsDiff {
  std::vector<std::string> problems;  // one line per metric missing, extra or out of tolerance
  bool ok() const { return problems.empty(); }
  std::string summary() const;
};

MetricsDiff compare_metrics(const MetricsTable& expected, const MetricsTable& actual);

}  // namespace divesim::snapshot
