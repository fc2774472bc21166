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

// The sim time a paced run should have reached. A frame rarely ends on a control tick, so each frame's
// share of sim time is added to a running target rather than measured from wherever the last tick
// landed: stepping "until past this frame's share" from the current time instead gains up to a tick
// per frame (at 40 frames/s and 50 Hz control, 1.6x real time).
class PaceClock {
 public:
  // The target after a frame of wall_dt. Restarts from sim_time when something else moved the run
  // since the last frame (reset, a step while paused, a restart), so no debt carries over.
  double target(double sim_time, double wall_dt, const RunPace& pace);
  // The frame ended at sim_time; behind: it ran out of wall-time budget, so the lag is dropped instead
  // of being caught up in a burst.
  void frame_ended(double sim_time, bool behind);
  // The pace changed: the next target starts from the run's time.
  void restart() { restart_ = true; }
  // Whether the next tick (from sim_time, tick long) belongs to this frame: it does when it ends nearer
  // the target than it starts, so the run stays within half a tick of the wall clock.
  static bool tick_due(double sim_time, double tick, double target) {
    return sim_time + 0.5 * tick <= target;
  }

 private:
  double target_ = 0.0;
  double frame_end_ = 0.0;  // the sim time the last frame ended at
  bool restart_ = true;
};

}  // namespace divesim::gui
