// How fast the simulation runs against the wall clock: real time, a factor faster, or as fast as the
// frame budget allows. Only the number of control ticks per frame depends on the clock; what happens
// at each tick (script actions, edits) depends on simulation time alone.
#pragma once

#include <string>

namespace divesim::gui {

struct RunPace {
  bool paused = false;
  bool as_fast_as_possible = false;
  double factor = 1.0;  // sim seconds per wall second when not as fast as possible

  // "realtime", "max" or a factor such as "4"; throws std::invalid_argument otherwise.
  static RunPace parse(const std::string& text);
  std::string label() const;
  // Sim seconds to aim for in a frame that took wall_dt (capped so a stall does not make a burst).
  double sim_seconds_for(double wall_dt) const;
};

}  // namespace divesim::gui
