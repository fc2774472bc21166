#include "sim/schedule_source.hpp"

#include <algorithm>

namespace divesim::sim {

ScheduleSource::ScheduleSource(std::vector<scenario::ScheduleEntry> schedule) : schedule_(std::move(schedule)) {
  std::stable_sort(schedule_.begin(), schedule_.end(),
                   [](const scenario::ScheduleEntry& a, const scenario::ScheduleEntry& b) { return a.control_tick < b.control_tick; });
}

Command ScheduleSource::at_tick(std::int64_t tick) const {
  Command c;
  for (const scenario::ScheduleEntry& e : schedule_) {
    if (e.control_tick > tick) break;
    if (e.stern) c.actuators.stern = *e.stern;
    if (e.rudder) c.actuators.rudder = *e.rudder;
    if (e.thrust) c.actuators.thrust = *e.thrust;
    if (e.propeller_rpm) c.actuators.propeller_rpm = *e.propeller_rpm;
  }
  return c;
}

Command ScheduleSource::update(const ControlInput& in) { return at_tick(in.tick); }

}  // namespace divesim::sim
