#include "sim/schedule_source.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace divesim::sim {

ScheduleSource::ScheduleSource(const scenario::Scenario& scenario) : ScheduleSource(scenario.schedule) {
  const auto& thrust = scenario.actuators.limits.thrust;
  speed_hold_.set("thrust_max", thrust.max);
  speed_hold_.set("thrust_min", thrust.min);
  speed_hold_.set("X_uu", scenario.vehicle.params.hydro.X_uu);
}

ScheduleSource::ScheduleSource(std::vector<scenario::ScheduleEntry> schedule)
    : schedule_(std::move(schedule)) {
  std::stable_sort(schedule_.begin(), schedule_.end(),
                   [](const scenario::ScheduleEntry& a, const scenario::ScheduleEntry& b) {
                     return a.control_tick < b.control_tick;
                   });
}

Command ScheduleSource::at_tick(std::int64_t tick) const {
  Command c;
  for (const scenario::ScheduleEntry& e : schedule_) {
    if (e.control_tick > tick) break;
    if (e.stern) c.actuators.stern = *e.stern;
    if (e.rudder) c.actuators.rudder = *e.rudder;
    if (e.thrust) {
      c.actuators.thrust = *e.thrust;
      c.speed_ref = std::numeric_limits<double>::quiet_NaN();
    }
    if (e.speed) c.speed_ref = *e.speed;
    if (e.propeller_rpm) c.actuators.propeller_rpm = *e.propeller_rpm;
  }
  return c;
}

Command ScheduleSource::update(const ControlInput& in) {
  Command c = at_tick(in.tick);
  if (!std::isnan(c.speed_ref)) {
    const double u = in.measured ? in.measured->u : in.state.nu[0];
    c.actuators.thrust = speed_hold_.update(c.speed_ref, u, in.dt);
  }
  return c;
}

}  // namespace divesim::sim
