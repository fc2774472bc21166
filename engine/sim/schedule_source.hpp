// The open-loop command source: the scenario's [[schedule]], piecewise constant, each entry's
// values in force from its control tick on and carried over until an entry changes them. Before
// the first entry every command is zero.
#pragma once

#include <vector>

#include "sim/command_source.hpp"
#include "scenario/scenario.hpp"

namespace divesim::sim {

class ScheduleSource final : public CommandSource {
 public:
  explicit ScheduleSource(std::vector<scenario::ScheduleEntry> schedule);

  std::string name() const override { return "open_loop"; }
  void reset() override {}
  Command update(const ControlInput& in) override;

  // The command in force at a control tick (what update() returns; no state involved).
  Command at_tick(std::int64_t tick) const;

 private:
  std::vector<scenario::ScheduleEntry> schedule_;
};

}  // namespace divesim::sim
