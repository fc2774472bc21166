#include "telemetry/run_summary.hpp"

#include <algorithm>
#include <stdexcept>

namespace divesim::telemetry {

RunSummary summarize(const Telemetry& telemetry) {
  const auto& s = telemetry.samples;
  if (s.empty()) throw std::invalid_argument("summarize: the telemetry has no samples");
  RunSummary r;
  r.samples = s.size();
  r.complete = telemetry.complete;
  r.t_end = s.back().t;
  r.start_depth = s.front().z;
  r.final_depth = s.back().z;
  r.depth_change = r.final_depth - r.start_depth;
  r.final_pitch = s.back().pitch;
  r.final_speed = s.back().u;
  r.min_pitch = r.max_pitch = s.front().pitch;
  for (const Sample& x : s) {
    r.min_pitch = std::min(r.min_pitch, x.pitch);
    r.max_pitch = std::max(r.max_pitch, x.pitch);
  }
  // The sample nearest to 75 % of the run, then the secant to the end.
  const double t_from = s.front().t + 0.75 * (r.t_end - s.front().t);
  const auto from =
      std::lower_bound(s.begin(), s.end(), t_from, [](const Sample& x, double t) { return x.t < t; });
  if (from != s.end() && from->t < r.t_end) r.late_depth_rate = (s.back().z - from->z) / (r.t_end - from->t);
  return r;
}

}  // namespace divesim::telemetry
