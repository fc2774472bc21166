// Checks of [environment], [sensors], [estimator] and [uncertainty] that need other sections: the
// wave update rate against the physics rate, the complementary filters' step limits against the
// control period, and one g for the plant, the accelerometer and the estimator.
#include <cmath>

#include "common/number_format.hpp"
#include "scenario/scenario_disturbance_sections.hpp"

namespace divesim::scenario::sections {

void check_disturbances(Scenario& s, TableReader root, bool timing_ok) {
  // The accelerometer feels the plant's gravity and the estimator removes the same g: the sim has one g.
  const double g = s.vehicle.params.gravity;
  if (s.sensors.sensors) s.sensors.sensors->gravity = g;
  s.sensors.estimator.gravity = g;
  if (!timing_ok) return;

  EnvironmentConfig& e = s.environment;
  const double physics_rate = 1.0 / s.physics.step;
  if (e.wave_update_rate > 0.0) {
    const double n = physics_rate / e.wave_update_rate;
    const double whole = std::round(n);
    if (whole < 1 || std::abs(n - whole) > 1e-9 * whole) {
      root.section("environment")
          .error("wave_update_rate_hz", "expected an integer divisor of the physics rate 1/step_s = " +
                                            common::format_number(physics_rate) + " Hz, got " +
                                            common::format_number(e.wave_update_rate) + " Hz");
    } else {
      e.physics_steps_per_wave_update = static_cast<std::int64_t>(whole);
    }
  } else {
    e.physics_steps_per_wave_update = 1;
  }

  // The filters step once per control tick with semi-implicit Euler (docs/environment.md §7).
  if (s.sensors.sensors && s.sensors.estimator.kind == world::EstimatorKind::Complementary) {
    const double dt = s.control_period();
    TableReader estimator = root.section("estimator");
    const double depth_wc = s.sensors.estimator.depth_complementary.crossover;
    const double pitch_wc = s.sensors.estimator.pitch_complementary.crossover;
    if (depth_wc * dt > 0.2)
      estimator.section("depth").error("crossover_rad_s",
                                       "expected crossover * control period <= 0.2 for a stable "
                                       "filter (control period " +
                                           common::format_number(dt) + " s: at most " +
                                           common::format_number(0.2 / dt) + " rad/s)");
    if (pitch_wc * dt > 0.5)
      estimator.section("pitch").error("crossover_rad_s",
                                       "expected crossover * control period <= 0.5 for a stable "
                                       "filter (control period " +
                                           common::format_number(dt) + " s: at most " +
                                           common::format_number(0.5 / dt) + " rad/s)");
  }
}

}  // namespace divesim::scenario::sections
