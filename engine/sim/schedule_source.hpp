// The open-loop command source: the scenario's [[schedule]], piecewise constant, each entry's
// values in force from its control tick on and carried over until an entry changes them. Before
// the first entry every command is zero. From an entry with speed_m_s on (until one with
// thrust_N), the thrust comes from the speed hold (control/speed_hold.hpp) on the measured surge
// speed, as in closed loop, and the held speed is the telemetry's speed reference.
#pragma once

#include <vector>

#include "control/speed_hold.hpp"
#include "scenario/scenario.hpp"
#include "sim/command_source.hpp"

namespace divesim::sim {

class ScheduleSource final : public CommandSource {
 public:
  // The speed hold, when an entry asks for it, gets the scenario's thrust limits and the vehicle's X_uu.
  explicit ScheduleSource(const scenario::Scenario& scenario);
  // Only the schedule (a speed hold with its default limits and gains).
  explicit ScheduleSource(std::vector<scenario::ScheduleEntry> schedule);

  std::string name() const override { return "open_loop"; }
  void reset() override { speed_hold_.reset(); }
  Command update(const ControlInput& in) override;

  // The command in force at a control tick, the speed hold aside: the thrust is the last thrust_N,
  // and speed_ref the held speed (NaN when a thrust is in force).
  Command at_tick(std::int64_t tick) const;

 private:
  std::vector<scenario::ScheduleEntry> schedule_;
  control::SpeedHold speed_hold_;
};

}  // namespace divesim::sim
