// A scenario as plain data: everything one run needs, parsed and validated by sim::load_scenario
// (sim/scenario_file.hpp) from a TOML file (docs/scenario-format.md). SI units and radians
// throughout; the file's degree and non-SI keys are converted on load.
//
// Adding a section (e.g. [control], [reference]): add its struct and a member here, and a
// parse/write pair in its own sim/scenario_<section>.cpp declared in sim/scenario_sections.hpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "control/actuator.hpp"
#include "model/types.hpp"
#include "model/vehicle_params.hpp"
#include "sim/vehicle_file.hpp"

namespace divesim::sim {

// [vehicle]: which vehicle file, and the values the scenario changes in it.
struct VehicleConfig {
  std::filesystem::path file;   // resolved path of the vehicle file
  VehicleOverrides overrides;   // as written in the scenario (absent = the file's value)
  model::VehicleParams params;  // the file with the overrides applied
};

// [physics]: plant and the three rates. Physics runs every step; commands every
// physics_steps_per_control physics steps; telemetry every control_ticks_per_output control ticks.
struct PhysicsConfig {
  std::string plant = "bullet";  // physics::plant_kinds()
  double step = 0.005;           // physics step [s]
  double control_rate = 50.0;    // [Hz], an integer divisor of the physics rate 1/step
  double output_rate = 10.0;     // [Hz], an integer divisor of control_rate
  bool seabed = true;            // Bullet plant only (the RK4 reference has no contacts)
  double seabed_depth = 200.0;   // [m]

  // Derived on load (exact integers; times are always tick * step, never accumulated).
  std::int64_t physics_steps_per_control = 10;
  std::int64_t control_ticks_per_output = 5;
};

// [initial]: the state at t = 0.
struct InitialState {
  model::RigidState state;  // eta = [x y z phi theta psi], nu = [u v w p q r]
};

// [actuators]: limits, rates and lag of stern plane and rudder; thrust limits.
struct ActuatorsConfig {
  control::ActuatorLimits limits;
};

// One [[schedule]] entry: from time t on, the given commands (the others carry over).
struct ScheduleEntry {
  double t = 0.0;                 // [s]
  std::int64_t control_tick = 0;  // first control tick at or after t (derived on load)
  std::optional<double> stern;    // stern-plane command [rad]
  std::optional<double> rudder;   // rudder command [rad]
  std::optional<double> thrust;   // thrust command [N]
};

struct Scenario {
  std::string name;         // defaults to the file's stem
  std::string description;  // one line for `divesim scenarios`
  std::filesystem::path source;  // the scenario file (for messages and provenance)
  double duration = 600.0;       // [s], a whole number of output periods
  std::uint64_t seed = 1;        // the one seed every random generator derives from

  VehicleConfig vehicle;
  PhysicsConfig physics;
  InitialState initial;
  ActuatorsConfig actuators;
  std::vector<ScheduleEntry> schedule;  // open-loop commands, strictly increasing t

  // Derived on load.
  std::int64_t control_ticks = 30000;  // duration * control_rate
  // One control tick [s] (a whole number of physics steps).
  double control_period() const { return static_cast<double>(physics.physics_steps_per_control) * physics.step; }
};

}  // namespace divesim::sim
