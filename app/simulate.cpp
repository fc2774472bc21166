#include "app/simulate.hpp"

#include <chrono>
#include <cstdio>

#include "app/cli_support.hpp"
#include "app/interrupt.hpp"
#include "common/number_format.hpp"

namespace divesim::app {

SimulatedRun simulate(sim::Simulation& simulation, const std::string& label, bool show_progress) {
  SimulatedRun out;
  int last_percent = -1;
  sim::RunCallbacks callbacks;
  if (show_progress) {
    callbacks.progress = [&](const sim::Progress& p) {
      const int percent = static_cast<int>(100 * p.control_tick / std::max<std::int64_t>(1, p.control_ticks));
      if (percent == last_percent) return;
      last_percent = percent;
      std::fprintf(stderr, "\r%s: %3d %%  t = %s / %s s", label.c_str(), percent, fixed(p.t, 1).c_str(),
                   common::format_number(p.duration).c_str());
      if (percent == 100) std::fputc('\n', stderr);
    };
  }
  callbacks.stop = [&] { return (out.stop_signal = interrupt_signal()) != 0; };
  const auto start = std::chrono::steady_clock::now();
  out.status = simulation.run(callbacks);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (show_progress && out.status != sim::RunStatus::Finished) std::fputc('\n', stderr);
  out.telemetry = simulation.take_telemetry();
  if (out.stop_signal != 0) {
    out.telemetry.complete = false;
    out.telemetry.stop_reason = "interrupted by " + interrupt_name(out.stop_signal) +
                                " at t = " + common::format_number(simulation.time()) + " s";
  }
  return out;
}

}  // namespace divesim::app
