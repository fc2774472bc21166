// A scenario as plain data: everything one run needs, parsed and validated by sim::load_scenario
// (sim/scenario_file.hpp) from a TOML file (docs/scenario-format.md). SI units and radians
// throughout; the file's degree and non-SI keys are converted on load.
//
// Adding a section (e.g. [control], [reference]): add its struct and a member here, and a
// parse/write pair in its own sim/scenario_<section>.cpp declared in sim/scenario_sections.hpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/actuator.hpp"
#include "model/types.hpp"
#include "model/vehicle_params.hpp"
#include "scenario/disturbance_config.hpp"
#include "scenario/vehicle_file.hpp"

namespace divesim::scenario {

// [vehicle]: which vehicle file, and the values the scenario changes in it.
struct VehicleConfig {
  std::filesystem::path file;   // resolved path of the vehicle file
  VehicleOverrides overrides;   // as written in the scenario (absent = the file's value)
  model::VehicleParams params;  // the file with the overrides applied (component_buildup: the stand-in
                                // of VehicleDescription, without hydrodynamic derivatives)
  std::string model = std::string(kCoefficientsFamily);  // the file's model family (kModelFamilies)
  std::optional<model::ComponentBuildupParams> buildup;  // component_buildup vehicles only
  std::optional<model::HullShape> shape;                 // how it is drawn (VehicleDescription)
  bool coefficients() const { return !buildup.has_value(); }
  // Vehicles with a propeller commanded in rpm ([actuators.propeller], propeller_rpm in the schedule).
  bool has_propeller() const { return buildup.has_value(); }
  bool operator==(const VehicleConfig&) const = default;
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
  bool operator==(const PhysicsConfig&) const = default;
};

// [initial]: the state at t = 0.
struct InitialState {
  model::RigidState state;  // eta = [x y z phi theta psi], nu = [u v w p q r]
  bool operator==(const InitialState&) const = default;
};

// [actuators]: limits, rates and lag of stern plane and rudder; thrust limits; the propeller (rpm)
// of vehicles that have one.
struct ActuatorsConfig {
  control::ActuatorLimits limits;
  std::optional<double> initial_rpm;  // applied rpm at t = 0; absent = the first command
  bool operator==(const ActuatorsConfig&) const = default;
};

// One [[schedule]] entry: from time t on, the given commands (the others carry over).
struct ScheduleEntry {
  double t = 0.0;                 // [s]
  std::int64_t control_tick = 0;  // first control tick at or after t (derived on load)
  std::optional<double> stern;    // stern-plane command [rad]
  std::optional<double> rudder;   // rudder command [rad]
  std::optional<double> thrust;   // thrust command [N]
  std::optional<double> speed;    // surge speed [m/s] the speed hold keeps from here on (instead of a thrust)
  std::optional<double> propeller_rpm;  // propeller command [rpm] (vehicles with a propeller)
  bool operator==(const ScheduleEntry&) const = default;
};

// [control]: closed loop, a registered controller (control/registry.hpp) with the speed hold.
// Absent: open loop from [[schedule]].
struct ControlConfig {
  std::string controller;                    // registry name
  std::map<std::string, double> params;      // [control.params] as written (cascades: "outer.x", "inner.y")
  std::map<std::string, double> speed_hold;  // [control.speed_hold] as written
  double rate = 0.0;                // controller updates per second [Hz]; a divisor of control_rate_hz
  bool model_from_vehicle = true;   // nominal-model parameters not written come from the vehicle
  std::filesystem::path rule_base;  // FLL file of the fuzzy loops (empty: the shipped one)

  // Derived on load: the controller runs every control_ticks_per_update control ticks.
  std::int64_t control_ticks_per_update = 1;
  bool operator==(const ControlConfig&) const = default;
};

// One [[reference.depth]] entry: from time t on the depth reference goes to depth, at once or, with
// a rate, as a ramp.
struct DepthPoint {
  double t = 0.0;              // [s]
  double depth = 0.0;          // [m]
  std::optional<double> rate;  // ramp rate [m/s]; absent = a step
  bool operator==(const DepthPoint&) const = default;
};

// One [[reference.pitch]] entry: from time t on the pitch command is pitch (pitch-loop controllers).
struct PitchPoint {
  double t = 0.0;      // [s]
  double pitch = 0.0;  // [rad]
  bool operator==(const PitchPoint&) const = default;
};

// [reference]: what the closed loop tracks.
struct ReferenceConfig {
  std::optional<double> speed;    // surge-speed reference [m/s]; absent = the initial surge speed
  std::vector<DepthPoint> depth;  // strictly increasing t; before the first, the initial depth
  std::vector<PitchPoint> pitch;  // strictly increasing t; before the first, the initial pitch
  bool operator==(const ReferenceConfig&) const = default;
};

struct Scenario {
  std::string name;              // defaults to the file's stem
  std::string description;       // one line for `divesim scenarios`
  std::filesystem::path source;  // the scenario file (for messages and provenance)
  double duration = 600.0;       // [s], a whole number of output periods
  std::uint64_t seed = 1;        // the one seed every random generator derives from

  VehicleConfig vehicle;
  PhysicsConfig physics;
  InitialState initial;
  ActuatorsConfig actuators;
  std::vector<ScheduleEntry> schedule;   // open-loop commands, strictly increasing t
  std::optional<ControlConfig> control;  // closed loop when present
  ReferenceConfig reference;             // what the closed loop tracks
  // [environment], [sensors] + [estimator], [uncertainty] (sim/disturbance_config.hpp).
  EnvironmentConfig environment;
  SensorsConfig sensors;
  UncertaintyConfig uncertainty;

  // Derived on load.
  std::int64_t control_ticks = 30000;  // duration * control_rate
  // One control tick [s] (a whole number of physics steps).
  double control_period() const {
    return static_cast<double>(physics.physics_steps_per_control) * physics.step;
  }
  bool operator==(const Scenario&) const = default;
};

}  // namespace divesim::scenario
