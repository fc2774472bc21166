// Step-response figures of a test trace (the product's metrics live in sim/metrics; these few lines
// keep the controller tests independent of it).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "dive_plane_rig.hpp"

namespace divesim::testing {

struct DepthStep {
  double t90 = std::numeric_limits<double>::quiet_NaN();
  double settle5 = std::numeric_limits<double>::quiet_NaN();  // last exit from the 5 % band
  double overshoot = 0;                                       // fraction of the step
  double final_depth = 0;
  double late_peak_to_peak = 0;  // over the last third of the run
};

inline DepthStep depth_step(const Trace& tr, double target) {
  DepthStep s;
  const double z0 = tr.z.front(), step = target - z0;
  double extreme = z0;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    if (std::isnan(s.t90) && (tr.z[k] - z0) / step >= 0.9) s.t90 = tr.t[k];
    if ((tr.z[k] - z0) / step > (extreme - z0) / step) extreme = tr.z[k];
  }
  s.overshoot = std::max(0.0, (extreme - target) / step);
  for (std::size_t k = tr.t.size(); k-- > 0;)
    if (std::abs(tr.z[k] - target) > 0.05 * std::abs(step)) {
      if (k + 1 < tr.t.size()) s.settle5 = tr.t[k + 1];
      break;
    }
  if (std::abs(tr.z.front() - target) <= 0.05 * std::abs(step)) s.settle5 = 0;
  s.final_depth = tr.z.back();
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 2 * tr.t.size() / 3; k < tr.t.size(); ++k) {
    lo = std::min(lo, tr.z[k]);
    hi = std::max(hi, tr.z[k]);
  }
  s.late_peak_to_peak = hi - lo;
  return s;
}

inline Trace depth_run(control::Controller& c, const model::VehicleParams& v, double speed, double target,
                       double duration) {
  DivePlaneRig rig(v, speed);
  control::Reference ref;
  ref.z = target;
  ref.u = speed;
  return run_closed_loop(
      c, rig, [&](double) { return ref; }, duration);
}

}  // namespace divesim::testing
