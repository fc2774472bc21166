// divesim run SCENARIO -o DIR: simulate, write DIR/telemetry.csv, DIR/scenario.toml (the resolved
// input, for provenance) and DIR/metrics.json (sim/run_output.hpp), print a summary.
// Bad input fails before anything is written.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/metrics_report.hpp"
#include "app/simulate.hpp"
#include "common/atomic_file.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/run_output.hpp"
#include "sim/simulation.hpp"
#include "telemetry/run_summary.hpp"

namespace divesim::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string output;
  bool quiet = false;
};

void print_summary(const scenario::Scenario& sc, const sim::Simulation& sim, const telemetry::RunSummary& r,
                   double wall_s, const std::filesystem::path& dir) {
  const auto& p = sc.physics;
  const std::int64_t physics_steps = sim.control_tick() * p.physics_steps_per_control;
  std::cout << "scenario   " << sc.name << " (" << p.plant << " plant; physics "
            << common::format_number(1.0 / p.step) << " Hz, control " << common::format_number(p.control_rate)
            << " Hz, output " << common::format_number(p.output_rate) << " Hz)\n";
  std::cout << "simulated  " << common::format_number(r.t_end) << " s of "
            << common::format_number(sc.duration) << " s: " << sim.control_tick() << " control ticks, "
            << physics_steps << " physics steps; wall " << fixed(wall_s, 3) << " s";
  if (wall_s > 0) std::cout << " (" << fixed(r.t_end / wall_s, 0) << "x real time)";
  std::cout << "\n";
  std::cout << "depth      " << fixed(r.start_depth, 3) << " -> " << fixed(r.final_depth, 3) << " m (change "
            << fixed(r.depth_change, 3, true) << " m); dz/dt over the last quarter "
            << fixed(r.late_depth_rate, 4, true) << " m/s\n";
  std::cout << "pitch      final " << fixed(common::rad_to_deg(r.final_pitch), 2) << " deg, min "
            << fixed(common::rad_to_deg(r.min_pitch), 2) << " deg, max "
            << fixed(common::rad_to_deg(r.max_pitch), 2) << " deg\n";
  std::cout << "speed      final u " << fixed(r.final_speed, 3) << " m/s\n";
  const sim::RunOutputPaths paths = sim::run_output_paths(dir);
  std::cout << "outputs    " << paths.telemetry.string() << " (" << r.samples << " samples), "
            << paths.scenario.string() << ", " << paths.metrics.string() << "\n";
}

void run(const RunOptions& opt) {
  install_interrupt_handlers();
  // Everything that can be wrong with the input is found before anything is created.
  const scenario::Scenario scenario = scenario::load_scenario(resolve_scenario(opt.scenario));
  const std::filesystem::path dir = output_dir(opt.output, scenario.name);
  try {
    common::ensure_writable_directory(dir);
  } catch (const common::OutputError& e) {
    std::cerr << "divesim run: " << e.what() << "\n";
    throw Exit(kExitBadInput);
  }

  sim::Simulation simulation(scenario);
  const bool show_progress = !opt.quiet && ::isatty(STDERR_FILENO);
  const SimulatedRun result = simulate(simulation, scenario.name, show_progress);
  const telemetry::Telemetry& telemetry = result.telemetry;
  const sim::RunStatus status = result.status;
  const int stop_signal = result.stop_signal;
  const telemetry::RunMetrics metrics = sim::write_run_output(dir, scenario, telemetry);
  print_summary(scenario, simulation, telemetry::summarize(telemetry), result.wall_s, dir);
  std::cout << metrics_line(metrics);

  if (status == sim::RunStatus::Failed) {
    std::cerr << "divesim run: the simulation stopped early: " << telemetry.stop_reason
              << "\n(telemetry.csv holds the samples up to then and is marked complete: false)\n";
    throw Exit(kExitIncomplete);
  }
  if (stop_signal != 0) {
    std::cerr << "divesim run: " << telemetry.stop_reason
              << "\n(telemetry.csv holds the samples up to then and is marked complete: false)\n";
    throw Exit(kExitInterrupted);
  }
}

}  // namespace

void register_run(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Simulate a scenario; write DIR/telemetry.csv, DIR/scenario.toml and DIR/metrics.json");
  cmd->add_option("scenario", opt->scenario,
                  "scenario file, or the name of a shipped one (see `divesim scenarios`)")
      ->required();
  cmd->add_option("-o,--output", opt->output, kOutputHelp);
  cmd->add_flag("-q,--quiet", opt->quiet, "no progress display on stderr");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace divesim::app
