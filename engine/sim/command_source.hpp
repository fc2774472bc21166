// Where the simulation's commands come from, once per control tick: the open-loop schedule of the
// scenario (ScheduleSource) or, closed loop, a control::Controller tracking a reference. The
// simulation loop only sees this interface; make_command_source is the one place that decides.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "model/types.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::scenario {
struct Scenario;
}

namespace divesim::sim {

// What the source sees at a control tick.
struct ControlInput {
  std::int64_t tick = 0;    // control tick index
  double t = 0;             // [s], exactly tick * control period
  double dt = 0;            // control period [s]
  model::RigidState state;  // the vehicle's true state
  // What the controller is told instead of the true state: the scenario's sensors through its
  // estimator, or in a current the true state with velocities through the water
  // (sim/surroundings.hpp); nullptr: use `state`. Valid during update().
  const control::Measurement* measured = nullptr;
  control::ActuatorFeedback feedback;  // what the actuators did with the previous command
};

// What it asks for, plus the references it tracks (NaN when it tracks none), for the telemetry.
struct Command {
  model::ActuatorState actuators;  // commanded stern [rad], rudder [rad], thrust [N]
  double depth_ref = std::numeric_limits<double>::quiet_NaN();  // [m]
  double pitch_cmd = std::numeric_limits<double>::quiet_NaN();  // [rad]
  double speed_ref = std::numeric_limits<double>::quiet_NaN();  // [m/s]
};

class CommandSource {
 public:
  virtual ~CommandSource() = default;
  virtual std::string name() const = 0;  // "open_loop", or the controller's registry name
  virtual void reset() = 0;
  virtual Command update(const ControlInput& in) = 0;

  // Internal signals recorded with every sample (names with units, e.g. "theta_m[rad]"); the list
  // is fixed for the source's lifetime. out.size() == signal_names().size().
  virtual std::vector<std::string> signal_names() const { return {}; }
  virtual void signal_values(std::span<double> out) const { (void)out; }
  // Parameters as run (recorded in the telemetry's metadata).
  virtual std::map<std::string, double> gains() const { return {}; }
  // Fills the Telemetry's presentation fields (explaining_signals, flags, gain_units).
  virtual void describe(telemetry::Telemetry& t) const { (void)t; }
};

// The seam between open and closed loop: the command source a scenario asks for. Today every
// scenario is open loop (its [[schedule]]); a [control] section will select a controller here.
std::unique_ptr<CommandSource> make_command_source(const scenario::Scenario& scenario);

}  // namespace divesim::sim
