// The pitch-command limit shared by the pitch and depth controllers: either the speed schedule of
// model.md §2.5 (the default) or a fixed value, both as parameters "schedule_theta_max" and
// "theta_max_deg".
#pragma once

#include "control/parameter_table.hpp"

namespace divesim::control {

struct PitchCommandLimit {
  double schedule = 1.0;       // flag: 1 = pitch_limit_for_speed(u), 0 = theta_max_deg
  double theta_max_deg = 8.0;  // fixed limit [deg] when not scheduled

  void add_parameters(ParameterTable& table);
  // Current limit [rad] at surge speed u.
  double limit(double u) const;
};

}  // namespace divesim::control
