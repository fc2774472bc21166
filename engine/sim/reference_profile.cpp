#include "sim/reference_profile.hpp"

#include <algorithm>
#include <cmath>

namespace divesim::sim {

ReferenceProfile::ReferenceProfile(const scenario::ReferenceConfig& config, const model::RigidState& initial)
    : pitch_(config.pitch),
      initial_depth_(initial.eta[2]),
      initial_pitch_(initial.eta[4]),
      speed_(config.speed.value_or(initial.nu[0])) {
  // Each segment starts where the previous one had got to by then (a ramp may be cut short).
  double value = initial_depth_;
  for (std::size_t i = 0; i < config.depth.size(); ++i) {
    const scenario::DepthPoint& p = config.depth[i];
    if (!depth_.empty()) {
      const Segment& prev = depth_.back();
      if (prev.rate > 0.0) {
        const double travel = std::min(prev.rate * (p.t - prev.t), std::abs(prev.to - prev.from));
        value = prev.from + std::copysign(travel, prev.to - prev.from);
      } else {
        value = prev.to;
      }
    }
    depth_.push_back({p.t, value, p.depth, p.rate.value_or(0.0)});
  }
}

control::Reference ReferenceProfile::at(double t) const {
  control::Reference ref;
  ref.u = speed_;
  ref.z = initial_depth_;
  // The last segment that has started.
  const auto seg = std::find_if(depth_.rbegin(), depth_.rend(), [t](const Segment& s) { return s.t <= t; });
  if (seg != depth_.rend()) {
    if (seg->rate > 0.0) {
      const double distance = std::abs(seg->to - seg->from);
      const double travel = seg->rate * (t - seg->t);
      const double direction = seg->to >= seg->from ? 1.0 : -1.0;
      if (travel < distance) {
        ref.z = seg->from + direction * travel;
        ref.z_dot = direction * seg->rate;
      } else {
        ref.z = seg->to;
      }
    } else {
      ref.z = seg->to;
    }
  }
  ref.theta = initial_pitch_;
  const auto p =
      std::find_if(pitch_.rbegin(), pitch_.rend(), [t](const scenario::PitchPoint& q) { return q.t <= t; });
  if (p != pitch_.rend()) ref.theta = p->pitch;
  return ref;
}

}  // namespace divesim::sim
