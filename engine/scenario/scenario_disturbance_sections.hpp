// Parse/write pairs of the scenario sections that describe the world around the vehicle and what
// the controller sees (sim/disturbance_config.hpp): [environment], [sensors] with [estimator], and
// [uncertainty]. Same contract as sim/scenario_sections.hpp: parse_* reads and range-checks its own
// keys into the document's Diagnostics, write_* emits the resolved values so that the written file
// loads back to the same Scenario. Sweep files (sim/sweep_file.hpp) reuse the parsers on their own
// tables, so a sweep's disturbance cases are written exactly like a scenario's sections.
#pragma once

#include <string>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/disturbance_config.hpp"
#include "scenario/scenario.hpp"
#include "scenario/toml_reader.hpp"
#include "scenario/toml_writer.hpp"

namespace divesim::scenario::sections {

// Keys written in degrees hold radians inside (degrees: whether this key is one of them); from_si
// writes the exact degree text that reads back to the same radians.
inline double to_si(double v, bool degrees) {
  return degrees ? common::deg_to_rad(v) : v;
}
inline std::string from_si(double v, bool degrees) {
  return degrees ? common::format_degrees_exact(v) : common::format_number(v);
}

// [environment]: [environment.current] (speed, direction, vertical Gauss-Markov processes and
// [[environment.current.profile]]), [[environment.waves.regular]], [environment.waves.irregular],
// [environment.hull], wave_update_rate_hz. The rate's divisibility is checked by check_disturbances.
EnvironmentConfig parse_environment(TableReader section);
void write_environment(const EnvironmentConfig& environment, TomlWriter& out);

// [sensors] (one sub-table per channel: [sensors.depth], [sensors.pitch], ...) and [estimator].
SensorsConfig parse_sensors(TableReader sensors, TableReader estimator);
void write_sensors(const SensorsConfig& sensors, TomlWriter& out);

// [uncertainty]: plant_linear_set and [[uncertainty.perturbation]]. Needs the parsed vehicle (the
// other linear set is loaded from the same file; its errors go to diag).
UncertaintyConfig parse_uncertainty(TableReader section, const VehicleConfig& vehicle,
                                    common::Diagnostics& diag);
void write_uncertainty(const UncertaintyConfig& uncertainty, TomlWriter& out);

// Checks that need [physics] or the vehicle: wave and sensor rates against the physics and control
// rates, the estimators' step limits, and one g for plant, sensors and estimator (filled in here).
// timing_ok: [physics] parsed cleanly.
void check_disturbances(Scenario& s, TableReader root, bool timing_ok);

}  // namespace divesim::scenario::sections
