// Closed-loop metrics as text for the terminal: one line after `divesim run`, a table for
// `divesim compare` (metrics.json holds the full set).
#pragma once

#include <string>
#include <vector>

#include "telemetry/metrics.hpp"

namespace divesim::app {

// "depth      t90 323.5 s, 5 % 392.7 s, 2 % 420.1 s, overshoot 0.0 %, steady error +0.002 m, ..."
// Empty when the run tracked no reference.
std::string metrics_line(const telemetry::RunMetrics& m);

struct ComparisonRow {
  telemetry::RunMetrics metrics;
  double wall_s = 0;
};

// One row per run, aligned columns; "-" for a figure the run never reached.
std::string comparison_table(const std::vector<ComparisonRow>& rows);

}  // namespace divesim::app
