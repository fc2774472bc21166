// The simulation loop (design.md §2): a Scenario becomes a plant (physics::make_plant on the vehicle's
// model::VehicleModel, either family of docs/vehicle-format.md), the
// actuators and a command source; stepping records Telemetry. Fixed steps and exact tick counts:
// time is always physics_tick * step, never a running sum.
//
//   physics    every step_s:               actuators advance toward the command, plant advances
//   control    every physics_steps_per_control physics steps: the command source is asked again
//   telemetry  every control_ticks_per_output control ticks (and at t = 0): one Sample
//
// Usable step by step (GUI, renderer: reset(), advance(), current()) or in one go (run()).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "control/actuator.hpp"
#include "model/types.hpp"
#include "model/vehicle_model.hpp"
#include "physics/plant.hpp"
#include "scenario/scenario.hpp"
#include "sim/command_source.hpp"
#include "sim/surroundings.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::sim {

enum class RunStatus {
  Running,   // more control ticks to go
  Finished,  // reached the scenario's duration
  Failed,    // stopped early: the state became non-finite (Telemetry::stop_reason says when and why)
};

struct Progress {
  std::int64_t control_tick = 0, control_ticks = 0;
  double t = 0, duration = 0;  // [s]
};

// What run() reports to and asks of its caller.
struct RunCallbacks {
  std::function<void(const Progress&)> progress;  // about every 1 % of the run and at its end
  std::function<bool()> stop;                     // asked after every control tick: true stops the run there
};

// The water around the hull at time t (currents, waves); still water when none is set.
using FlowSource = std::function<model::Flow(double t, const model::RigidState& state)>;

class Simulation {
 public:
  // The command source the scenario asks for (sim::make_command_source).
  explicit Simulation(const scenario::Scenario& scenario);
  // A given command source (tests, the GUI's live controller).
  Simulation(const scenario::Scenario& scenario, std::unique_ptr<CommandSource> source);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Back to t = 0: initial state, actuators at rest (thrust at its first command), source reset,
  // telemetry cleared and its first sample recorded.
  void reset();
  // One control tick: the physics steps under the current command, then the next command.
  RunStatus advance();
  // Advances to the end, the first failure, or until callbacks.stop() says so; returns the status
  // then (Running when stopped: more control ticks to go).
  RunStatus run(const RunCallbacks& callbacks = {});

  RunStatus status() const { return status_; }
  // The state now, with the command in force from now on and the actuators' applied positions.
  const telemetry::Sample& current() const { return current_; }
  double time() const;
  std::int64_t control_tick() const { return control_tick_; }
  std::int64_t control_ticks() const { return scenario_.control_ticks; }
  const telemetry::Telemetry& telemetry() const { return telemetry_; }
  telemetry::Telemetry take_telemetry() { return std::move(telemetry_); }

  const scenario::Scenario& scenario() const { return scenario_; }
  const model::RigidState& state() const { return state_; }
  const control::ActuatorSet& actuators() const { return actuators_; }
  CommandSource& command_source() { return *source_; }
  // Current, waves, sensors and estimator of the scenario (sim/surroundings.hpp), and the plant's
  // parameters (the vehicle's, or with [uncertainty] the perturbed ones the controller does not know).
  const Surroundings& surroundings() const { return *surroundings_; }
  // For a component build-up vehicle plant_parameters() is the stand-in of scenario::VehicleDescription;
  // vehicle_model() is the model the plant integrates, whatever the family.
  const model::VehicleParams& plant_parameters() const { return plant_params_; }
  const model::VehicleModel& vehicle_model() const { return *vehicle_model_; }
  // Set before reset() or between ticks; takes effect from the next physics step and replaces the
  // scenario's [environment].
  void set_flow_source(FlowSource flow) { flow_ = std::move(flow); }

 private:
  void issue_command();  // asks the source for the command at the current control tick
  void update_sample();  // current_ from the state, the command and the actuators now
  void record();
  bool step_physics();  // one physics tick; false (and status_ = Failed) on a non-finite state
  void fail(const std::string& why);

  scenario::Scenario scenario_;
  model::VehicleParams plant_params_;
  // The force model the plant integrates (model::Hydrodynamics of plant_params_, or the scenario's
  // component build-up vehicle).
  std::shared_ptr<const model::VehicleModel> vehicle_model_;
  std::unique_ptr<physics::Plant> plant_;
  control::ActuatorSet actuators_;
  std::unique_ptr<CommandSource> source_;
  std::unique_ptr<Surroundings> surroundings_;
  FlowSource flow_;

  std::int64_t physics_tick_ = 0;
  std::int64_t control_tick_ = 0;
  model::RigidState state_;
  Command command_;
  telemetry::Sample current_;
  telemetry::Telemetry telemetry_;
  RunStatus status_ = RunStatus::Running;
};

}  // namespace divesim::sim
