// The closed-loop command source: a registered controller (control/registry.hpp) tracking the
// scenario's [reference], the surge-speed hold on the thrust (or, for vehicles with a propeller in
// rpm, control::PropellerSpeedHold on the shaft speed), and the [[schedule]]'s rudder. For a
// component build-up vehicle the nominal-model parameters come from its linearisation at the
// reference speed (nominal_model_parameters below). The
// controller sees ControlInput::measured when the scenario has sensors or a current (sim/surroundings.hpp),
// else the true state, and runs every ControlConfig::control_ticks_per_update control ticks; its
// command is held in between.
#pragma once

#include <functional>
#include <memory>

#include "control/controller.hpp"
#include "control/registry.hpp"
#include "control/speed_hold.hpp"
#include "model/component_buildup.hpp"
#include "sim/command_source.hpp"
#include "sim/reference_profile.hpp"
#include "sim/schedule_source.hpp"

namespace divesim::sim {

// The nominal-model parameters a controller may take from the vehicle when the scenario does not
// give them: M_uw, M_uq, M_qq, BG_B (= z_G W - z_B B), M_ds, J_pitch (= I_y - M_qdot), X_uu.
std::map<std::string, double> nominal_model_parameters(const model::VehicleParams& vehicle);
// The same for a component build-up vehicle, from its model linearised about straight and level
// flight at surge speed u [m/s] (central differences of the pitch moment): M_uw = dM/dw / u,
// M_uq = dM/dq / u, M_ds = dM/d(delta_s) / u^2, M_qq from the curvature in q (at most 0), BG_B and
// J_pitch = M(5,5) of the mass matrix; X_uu = X(u) / u^2 of the hull without the propeller.
std::map<std::string, double> nominal_model_parameters(const model::ComponentBuildup& vehicle, double u);
// The shaft speed [rpm] at which the propeller holds surge speed u [m/s] in straight and level flight
// (bisection on the surge force; the vehicle's max_rpm when even that is too little).
double steady_rpm(const model::ComponentBuildup& vehicle, double u);

// The parameters the controller of config is built with: the written ones, plus (with
// model_from_vehicle) every nominal-model parameter it has that was not written. Cascade children
// match by the last part of the name ("inner.BG_B").
std::map<std::string, double> controller_parameters(const scenario::ControlConfig& config,
                                                    const model::VehicleParams& vehicle);
// The same from a nominal-model table (either family).
std::map<std::string, double> controller_parameters(const scenario::ControlConfig& config,
                                                    const std::map<std::string, double>& model);

// The speed hold in force, as the GUI's panel shows it: which law, its parameters with the values in
// force, and its signals with their latest values (the speed_hold.* gains and signals of the telemetry).
struct SpeedHoldView {
  bool rpm = false;  // control::PropellerSpeedHold (rpm) or control::SpeedHold (thrust [N])
  std::vector<control::ParamInfo> parameters;
  std::vector<double> values;
  std::vector<control::SignalInfo> signals;
  std::vector<double> signal_values;
};

// The Telemetry's presentation fields from the controller's declarations (names as the telemetry
// records them: signals with "[unit]", gains as parameters).
void describe_controller(const control::Controller& c, telemetry::Telemetry& t);
// The same for a recorded run, from a controller of t.controller's name made by the registry; false
// (t unchanged) when the name is not a registered controller (open_loop).
bool describe_registered_controller(telemetry::Telemetry& t);

class ClosedLoopSource final : public CommandSource {
 public:
  // Throws std::invalid_argument for a controller or parameter the registry refuses (a loaded
  // scenario has been checked already).
  explicit ClosedLoopSource(const scenario::Scenario& scenario);
  // A controller made elsewhere (a Python controller, python/py_controller.hpp) in place of the
  // registered one: the scenario's [control] section gives the rate and the speed hold as before, and
  // the controller gets what a registered one would be built with (controller_parameters) for the
  // parameters it declares; the scenario's other [control.params] are left out.
  ClosedLoopSource(const scenario::Scenario& scenario, control::ControllerPtr controller,
                   control::ControllerRole role);

  std::string name() const override { return std::string(controller_->name()); }
  void reset() override;
  Command update(const ControlInput& in) override;
  std::vector<std::string> signal_names() const override;
  void signal_values(std::span<double> out) const override;
  std::map<std::string, double> gains() const override;
  void describe(telemetry::Telemetry& t) const override { describe_controller(*controller_, t); }

  control::Controller& controller() { return *controller_; }
  // The GUI's live reference edits: a profile is a pure function of t, so a config that only adds
  // points at or after the current time leaves everything already run unchanged.
  void set_reference(const scenario::ReferenceConfig& config, const model::RigidState& initial) {
    reference_ = ReferenceProfile(config, initial);
  }
  control::SpeedHold& speed_hold() { return speed_hold_; }
  bool drives_propeller() const { return propeller_; }
  SpeedHoldView speed_hold_view() const;

 private:
  // Builds the controller given the vehicle's nominal-model parameters (nominal_model_parameters).
  using ControllerMaker = std::function<control::ControllerPtr(const std::map<std::string, double>& model)>;
  ClosedLoopSource(const scenario::Scenario& scenario, control::ControllerRole role,
                   const ControllerMaker& make);

  control::ControllerPtr controller_;
  control::ControllerRole role_;
  control::SpeedHold speed_hold_;
  control::PropellerSpeedHold rpm_hold_;
  bool propeller_ = false;
  ReferenceProfile reference_;
  ScheduleSource rudder_;
  std::int64_t ticks_per_update_;
  std::size_t controller_signals_, speed_signals_;
  Command held_;
};

}  // namespace divesim::sim
