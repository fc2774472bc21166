// Stated tolerances of the snapshot suite. A value passes when |actual - expected| <= abs + rel * |expected|;
// NaN matches only NaN. On the platform the goldens were made on (Debian 12, amd64, GCC 12) a rerun is
// byte-identical, so these bounds only absorb last-ulp differences of libm and CPU dispatch that a long
// run may grow; they are orders of magnitude below what a 1 % change of a coefficient or a gain moves
// (docs/snapshots.md shows the measurements).
#pragma once

#include <string>

namespace divesim::snapshot {

struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
  bool accepts(double expected, double actual) const;
  double bound(double expected) const;
};

// By the unit suffix of a telemetry column (t_s, *_m, *_rad, *_m_s, *_rad_s, *_N) and, for the controller's
// signals, one bound for all of them.
Tolerance telemetry_tolerance(const std::string& column);

// By metric name (metrics_table.hpp): times picked from the sample grid must land on the same sample.
Tolerance metric_tolerance(const std::string& metric);

}  // namespace divesim::snapshot
