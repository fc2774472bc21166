// A dive that runs while it is being tuned: the scenario as edited, the simulation running it and the
// controller inside it. The simulation is always built from the edited scenario's own TOML text, so what
// runs is exactly what Save writes and what `divesim run` reads back.
//
// Edits the file format can hold are made to the scenario: a depth (pitch) reference change becomes a
// [[reference.depth]] ([[reference.pitch]]) step half a control period after now, so the next control
// tick already follows it and the saved file replays it at the same tick. Gains, speed, controller and
// disturbance switches made before the first step rebuild the run; gain and speed changes made later are
// applied live and the session remembers when (tuned_live_at): the saved file then holds the new values
// from t = 0, which Reset replays exactly.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "control/controller.hpp"
#include "scenario/scenario.hpp"
#include "sim/closed_loop_source.hpp"
#include "sim/simulation.hpp"

namespace divesim::gui {

// The controller a scenario without [control] is tuned with: the thesis' cascade.
inline constexpr const char* kDefaultController = "fuzzy_mrac";

class LiveSession {
 public:
  // Adds a [control] section (kDefaultController, holding the initial depth) to an open-loop scenario.
  // Throws sim::InputError when the scenario does not survive its own TOML round trip.
  explicit LiveSession(scenario::Scenario scenario);

  const scenario::Scenario& scenario() const { return edited_; }
  const sim::Simulation& simulation() const { return *simulation_; }
  const control::Controller& controller() const { return source_->controller(); }
  control::ControllerRole role() const { return role_; }
  // The speed hold of the run: the thrust PI, or the rpm PI of a vehicle with a propeller.
  sim::SpeedHoldView speed_hold() const { return source_->speed_hold_view(); }

  // One control tick; does nothing once the run has finished or failed.
  sim::RunStatus step();
  // A new run of the edited scenario from t = 0.
  void reset();
  double time() const { return simulation_->time(); }
  bool at_start() const { return simulation_->control_tick() == 0; }
  bool running() const { return simulation_->status() == sim::RunStatus::Running; }
  // Counts the runs built so far: changes whenever simulation() is a new run (reset, restart, edit).
  std::size_t run_number() const { return runs_; }

  // A controller parameter by its registry name (cascades: "inner.gamma"). Throws std::invalid_argument
  // naming the parameter and its range.
  void set_parameter(const std::string& name, double value);
  void choose_controller(const std::string& name);

  // The references in force at the next control tick.
  double depth_reference() const;  // [m]
  double pitch_reference() const;  // [rad]
  double speed_reference() const;  // [m/s]
  void set_depth_reference(double depth_m);
  void set_pitch_reference(double pitch_rad);
  void set_speed_reference(double speed_m_s);

  // Currents and waves ([environment]) and sensor noise ([sensors]) of the scenario as loaded; switching
  // them restarts the run (they shape the random streams from t = 0).
  bool has_environment() const { return !original_environment_.still_water(); }
  bool environment_on() const { return !edited_.environment.still_water(); }
  void set_environment(bool on);
  bool has_sensors() const { return original_sensors_.sensors.has_value(); }
  bool sensors_on() const { return edited_.sensors.sensors.has_value(); }
  void set_sensors(bool on);

  // The first sim time a live edit was made that the saved file states from t = 0 instead.
  std::optional<double> tuned_live_at() const { return tuned_live_at_; }

  std::string scenario_toml() const;
  void save_scenario(const std::filesystem::path& file) const;
  void save_telemetry(const std::filesystem::path& file) const;

 private:
  void rebuild();
  double next_edit_time() const;  // half a control period after now
  void note_live_edit();

  scenario::Scenario edited_;
  scenario::EnvironmentConfig original_environment_;
  scenario::SensorsConfig original_sensors_;
  std::unique_ptr<sim::Simulation> simulation_;
  sim::ClosedLoopSource* source_ = nullptr;  // owned by simulation_
  control::ControllerRole role_ = control::ControllerRole::Depth;
  std::optional<double> tuned_live_at_;
  std::size_t runs_ = 0;
};

}  // namespace divesim::gui
