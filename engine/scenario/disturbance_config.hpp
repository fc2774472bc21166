// What a scenario says about the world around the vehicle and about what the controller gets to see
// (docs/scenario-format.md, sections [environment], [sensors], [estimator], [uncertainty]): plain
// data, parsed and range-checked by sim/scenario_environment.cpp, scenario_sensors.cpp and
// scenario_uncertainty.cpp, turned into running objects by sim/surroundings.hpp. Absent sections
// leave the run as it was without them: still water, the true state, the nominal plant.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "model/vehicle_params.hpp"
#include "world/environment.hpp"
#include "world/sensors.hpp"
#include "world/state_estimator.hpp"
#include "world/uncertainty.hpp"

namespace divesim::scenario {

// [environment]: current, waves, and the hull's strip model for the wave loads.
struct EnvironmentConfig {
  world::EnvironmentParams params;  // no current and no wave components = still water
  // How often the wave loads are evaluated [Hz] (the current is evaluated every physics step).
  // 0 = every physics step. Between updates the loads are interpolated linearly from evaluations at
  // both ends of the interval (sim/surroundings.hpp). A many-component sea is costly to evaluate
  // (bench_env WaveLoads), so a Monte Carlo sweep evaluates it at a few Hz: the waves that reach a hull
  // at depth have periods of several seconds. A divisor of the physics rate.
  double wave_update_rate = 0.0;
  // Derived on load: physics steps per wave evaluation (1 when wave_update_rate is 0).
  std::int64_t physics_steps_per_wave_update = 1;

  bool still_water() const {
    return !params.current && params.waves.regular.empty() && !params.waves.irregular;
  }
  bool operator==(const EnvironmentConfig&) const = default;
};

// [sensors] and [estimator]: when [sensors] is present the controller sees the sensor readings
// (through the estimator, "raw" by default) instead of the true state.
struct SensorsConfig {
  std::optional<world::SensorParams> sensors;  // absent: the controller sees the true state
  world::EstimatorParams estimator;            // used only with sensors
  bool operator==(const SensorsConfig&) const = default;
};

// [uncertainty]: the plant differs from the vehicle the controllers were given.
struct UncertaintyConfig {
  // The plant's nominal parameters before the perturbations: the scenario's vehicle, or the same
  // vehicle file with the other linear set (plant_linear_set, docs/model.md §1.4) - the controllers
  // keep the scenario's vehicle either way.
  std::optional<std::string> plant_linear_set;  // "A" or "B"; absent = the scenario's set
  model::VehicleParams plant_nominal;           // derived on load
  world::UncertaintySpec spec;                  // drawn from the scenario seed for every run

  bool present = false;  // the section was written (a plant differing from the vehicle)
  bool operator==(const UncertaintyConfig&) const = default;
};

}  // namespace divesim::scenario
