#include "render/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace divesim::render {

Eigen::Vector3f fleet_colour(std::size_t k) {
  static const Eigen::Vector3f kColours[] = {
      {0.95F, 0.74F, 0.06F},  // the hull's own yellow (hull_albedo)
      {0.25F, 0.90F, 0.20F},  // green
      {0.78F, 0.42F, 1.00F},  // violet
      {1.00F, 0.45F, 0.05F},  // orange
      {0.95F, 0.95F, 0.95F},  // white
      {0.30F, 0.55F, 1.00F},  // blue
  };
  return kColours[k % std::size(kColours)];
}

Fleet::Fleet(std::vector<FleetMember> members, double video_speed, double spacing_m, bool along_heading)
    : members_(std::move(members)), spacing_m_(spacing_m) {
  if (members_.empty()) throw std::invalid_argument("a fleet needs at least one run");
  for (const auto& m : members_) {
    if (m.telemetry == nullptr)
      throw std::invalid_argument("fleet member '" + m.label + "' has no telemetry");
    timelines_.emplace_back(*m.telemetry, video_speed);
  }
  // Across the first run's start heading, to starboard in member order (or along it, the first run
  // ahead), centred on the start.
  const double yaw = members_.front().telemetry->samples.front().yaw;
  const Eigen::Vector3d direction = along_heading ? Eigen::Vector3d(-std::cos(yaw), -std::sin(yaw), 0.0)
                                                  : Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
  const double middle = 0.5 * static_cast<double>(members_.size() - 1);
  for (std::size_t k = 0; k < members_.size(); ++k)
    offsets_.push_back((static_cast<double>(k) - middle) * spacing_m_ * direction);
}

double Fleet::start_time() const {
  double t = timelines_.front().start_time();
  for (const auto& timeline : timelines_) t = std::min(t, timeline.start_time());
  return t;
}

double Fleet::end_time() const {
  double t = timelines_.front().end_time();
  for (const auto& timeline : timelines_) t = std::max(t, timeline.end_time());
  return t;
}

}  // namespace divesim::render
