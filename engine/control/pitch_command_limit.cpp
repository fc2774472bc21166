#include "control/pitch_command_limit.hpp"

#include <numbers>

#include "control/speed_schedule.hpp"

namespace divesim::control {

void PitchCommandLimit::add_parameters(ParameterTable& t) {
  t.add("schedule_theta_max", "-",
        "1: pitch-command limit from the speed schedule (8 deg at 0.5 m/s ... 25 deg at 2 m/s); "
        "0: theta_max_deg",
        0.0, 1.0, &schedule, ParamKind::Flag);
  t.add("theta_max_deg", "deg", "pitch-command limit when schedule_theta_max = 0", 0.1, 90.0, &theta_max_deg);
}

double PitchCommandLimit::limit(double u) const {
  return schedule != 0.0 ? pitch_limit_for_speed(u) : theta_max_deg * std::numbers::pi / 180.0;
}

}  // namespace divesim::control
