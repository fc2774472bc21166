// Compares a run's golden-thinned telemetry with the committed golden: the run's identity (scenario,
// controller, gains, completeness) exactly, the columns and sample times exactly, every value within its
// column's tolerance (tolerance.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "telemetry/telemetry.hpp"

namespace divesim::snapshot {

struct ValueMismatch {
  double t = 0.0;
  std::string column;
  double expected = 0.0, actual = 0.0, bound = 0.0;
};

struct ColumnWorst {
  std::string column;
  std::size_t violations = 0;
  double worst_excess = 0.0;  // largest |actual - expected| / bound among the violations
  double t = 0.0, expected = 0.0, actual = 0.0, bound = 0.0;
};

struct TelemetryDiff {
  std::vector<std::string> structural;    // differences of identity or shape (values are not compared when
                                          // the columns or the sample count differ)
  std::vector<ValueMismatch> mismatches;  // every value outside its tolerance
  std::vector<ColumnWorst> columns;       // per column with violations, in column order
  bool ok() const { return structural.empty() && mismatches.empty(); }
  // Readable summary: the structural differences, or the worst violation of each column.
  std::string summary() const;
  // One row per mismatch: t_s,column,expected,actual,abs_diff,bound.
  std::string csv() const;
};

// Column names of a telemetry in file order (fixed columns, then signals).
std::vector<std::string> telemetry_columns(const telemetry::Telemetry& telemetry);
// The values of one sample in that order.
std::vector<double> sample_values(const telemetry::Sample& sample);

TelemetryDiff compare_telemetry(const telemetry::Telemetry& expected, const telemetry::Telemetry& actual);

}  // namespace divesim::snapshot
