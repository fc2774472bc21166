#include "sim/command_source.hpp"

#include "sim/scenario.hpp"
#include "sim/schedule_source.hpp"

namespace divesim::sim {

std::unique_ptr<CommandSource> make_command_source(const Scenario& scenario) {
  // Closed loop plugs in here: when the scenario has a [control] section, build the controller
  // (control::create_controller) and its reference, and return that source instead.
  return std::make_unique<ScheduleSource>(scenario.schedule);
}

}  // namespace divesim::sim
