// Several runs of one scenario drawn in the same water, for `divesim compare --render`: each vehicle's
// telemetry as a Timeline, its paint (hull, trail, label and chart colour), its name and its
// step-response figures for the table at the end. The runs all start from the same point; to be seen
// side by side they are drawn offset across the start heading (along it for the side camera, which
// looks across it), in the picture only (offset()).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "render/timeline.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::render {

struct FleetMember {
  const telemetry::Telemetry* telemetry = nullptr;   // outlives the Fleet
  std::string label;                                 // the controller's name
  Eigen::Vector3f colour = Eigen::Vector3f::Ones();  // RGB in [0, 1]: fleet_colour(k)
  std::string t90, overshoot;                        // as the table at the end shows them ("323.5 s")
};

// The k-th colour of the fleet (cycling after six): the hull's own yellow first, then hues that stay
// apart from the water, the trail's cyan and the reference's red-magenta under the scene's lighting.
Eigen::Vector3f fleet_colour(std::size_t k);

class Fleet {
 public:
  // video_speed: sim seconds per video second (the timelines' propeller spin, Timeline). spacing_m: how
  // far apart the vehicles are drawn, across the first one's start heading (along_heading: along it),
  // centred on the start. Throws std::invalid_argument without members (or with one without telemetry).
  Fleet(std::vector<FleetMember> members, double video_speed = 1.0, double spacing_m = 4.0,
        bool along_heading = false);

  std::size_t size() const { return members_.size(); }
  const FleetMember& member(std::size_t k) const { return members_[k]; }
  const Timeline& timeline(std::size_t k) const { return timelines_[k]; }
  // Where member k is drawn relative to where it is (NED [m], horizontal): the picture only.
  const Eigen::Vector3d& offset(std::size_t k) const { return offsets_[k]; }
  double spacing_m() const { return spacing_m_; }
  double start_time() const;  // the earliest start
  double end_time() const;    // the latest end (a run that stopped early stays where it stopped)

  // From this sim time on the HUD shows the table of step-response figures (default: never).
  double results_from_t = std::numeric_limits<double>::infinity();

 private:
  std::vector<FleetMember> members_;
  std::vector<Timeline> timelines_;
  std::vector<Eigen::Vector3d> offsets_;
  double spacing_m_;
};

}  // namespace divesim::render
