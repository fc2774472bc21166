// The one interruptible run loop of the commands that simulate in the foreground (run, render,
// compare): progress on a terminal, a stop between two control ticks at SIGINT or SIGTERM
// (app/interrupt.hpp), and the telemetry so far marked incomplete with the reason.
#pragma once

#include <string>

#include "sim/simulation.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::app {

struct SimulatedRun {
  sim::RunStatus status = sim::RunStatus::Running;
  int stop_signal = 0;  // the signal that stopped the run, or 0
  double wall_s = 0;    // wall time of the simulation [s]
  telemetry::Telemetry
      telemetry;  // taken from the simulation; stop_reason says "interrupted by ..." when stopped
};

// Runs `simulation` to its end; with show_progress, "label: NN %  t = T / D s" on stderr.
// install_interrupt_handlers() must have been called.
SimulatedRun simulate(sim::Simulation& simulation, const std::string& label, bool show_progress);

}  // namespace divesim::app
