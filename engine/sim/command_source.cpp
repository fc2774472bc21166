#include "sim/command_source.hpp"

#include "scenario/scenario.hpp"
#include "sim/closed_loop_source.hpp"
#include "sim/schedule_source.hpp"

namespace divesim::sim {

std::unique_ptr<CommandSource> make_command_source(const scenario::Scenario& scenario) {
  if (scenario.control) return std::make_unique<ClosedLoopSource>(scenario);
  return std::make_unique<ScheduleSource>(scenario);
}

}  // namespace divesim::sim
