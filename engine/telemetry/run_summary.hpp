// The few numbers a person looks at first after a run, computed from its telemetry alone (so they
// can be recomputed from a telemetry.csv too).
#pragma once

#include <cstddef>

#include "telemetry/telemetry.hpp"

namespace divesim::telemetry {

struct RunSummary {
  std::size_t samples = 0;
  double t_end = 0;                                           // last sample [s]
  double start_depth = 0, final_depth = 0, depth_change = 0;  // [m]
  double final_pitch = 0, min_pitch = 0, max_pitch = 0;       // [rad]
  double final_speed = 0;                                     // surge u [m/s]
  // Mean depth rate over the last quarter of the run [m/s]: the steady climb or sink rate of an
  // open-loop manoeuvre once the transient has died out.
  double late_depth_rate = 0;
  bool complete = true;
};

// Needs at least one sample; a single sample gives zero rates.
RunSummary summarize(const Telemetry& telemetry);

}  // namespace divesim::telemetry
