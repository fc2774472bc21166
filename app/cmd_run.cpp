// divesim run SCENARIO -o DIR: simulate, write DIR/telemetry.csv and DIR/scenario.toml (the
// resolved input, for provenance), print a summary. Bad input fails before anything is written.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/metrics_report.hpp"
#include "common/atomic_file.hpp"
#include "common/units.hpp"
#include "telemetry/metrics.hpp"
#include "common/number_format.hpp"
#include "telemetry/run_summary.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string output;
  bool quiet = false;
};

void print_summary(const scenario::Scenario& sc, const sim::Simulation& sim, const telemetry::RunSummary& r, double wall_s,
                   const std::filesystem::path& dir) {
  const auto& p = sc.physics;
  const std::int64_t physics_steps = sim.control_tick() * p.physics_steps_per_control;
  std::cout << "scenario   " << sc.name << " (" << p.plant << " plant; physics " << common::format_number(1.0 / p.step)
            << " Hz, control " << common::format_number(p.control_rate) << " Hz, output " << common::format_number(p.output_rate)
            << " Hz)\n";
  std::cout << "simulated  " << common::format_number(r.t_end) << " s of " << common::format_number(sc.duration) << " s: "
            << sim.control_tick() << " control ticks, " << physics_steps << " physics steps; wall " << fixed(wall_s, 3)
            << " s";
  if (wall_s > 0) std::cout << " (" << fixed(r.t_end / wall_s, 0) << "x real time)";
  std::cout << "\n";
  std::cout << "depth      " << fixed(r.start_depth, 3) << " -> " << fixed(r.final_depth, 3) << " m (change "
            << fixed(r.depth_change, 3, true) << " m); dz/dt over the last quarter " << fixed(r.late_depth_rate, 4, true)
            << " m/s\n";
  std::cout << "pitch      final " << fixed(common::rad_to_deg(r.final_pitch), 2) << " deg, min "
            << fixed(common::rad_to_deg(r.min_pitch), 2) << " deg, max " << fixed(common::rad_to_deg(r.max_pitch), 2) << " deg\n";
  std::cout << "speed      final u " << fixed(r.final_speed, 3) << " m/s\n";
  std::cout << "outputs    " << (dir / "telemetry.csv").string() << " (" << r.samples << " samples), "
            << (dir / "scenario.toml").string() << ", " << (dir / "metrics.json").string() << "\n";
}

void run(const RunOptions& opt) {
  install_interrupt_handlers();
  // Everything that can be wrong with the input is found before anything is created.
  const scenario::Scenario scenario = scenario::load_scenario(resolve_scenario(opt.scenario));
  const std::filesystem::path dir(opt.output);
  try {
    common::ensure_writable_directory(dir);
  } catch (const common::OutputError& e) {
    std::cerr << "divesim run: " << e.what() << "\n";
    throw Exit(kExitBadInput);
  }

  sim::Simulation simulation(scenario);
  const bool show_progress = !opt.quiet && ::isatty(STDERR_FILENO);
  int last_percent = -1;
  const auto start = std::chrono::steady_clock::now();
  auto show = [&](const sim::Progress& p) {
    if (!show_progress) return;
    const int percent = static_cast<int>(100 * p.control_tick / std::max<std::int64_t>(1, p.control_ticks));
    if (percent == last_percent) return;
    last_percent = percent;
    std::fprintf(stderr, "\r%s: %3d %%  t = %s / %s s", scenario.name.c_str(), percent, fixed(p.t, 1).c_str(),
                 common::format_number(p.duration).c_str());
    if (percent == 100) std::fputc('\n', stderr);
  };
  // Tick by tick rather than Simulation::run, so a signal stops the run between two control ticks.
  const std::int64_t every = std::max<std::int64_t>(1, simulation.control_ticks() / 100);
  sim::RunStatus status = simulation.status();
  int stop_signal = 0;
  while (status == sim::RunStatus::Running && (stop_signal = interrupt_signal()) == 0) {
    status = simulation.advance();
    if (simulation.control_tick() % every == 0 || status != sim::RunStatus::Running) {
      show({simulation.control_tick(), simulation.control_ticks(), simulation.time(), scenario.duration});
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (show_progress && status != sim::RunStatus::Finished) std::fputc('\n', stderr);

  telemetry::Telemetry telemetry = simulation.take_telemetry();
  if (stop_signal != 0) {
    telemetry.complete = false;
    telemetry.stop_reason = "interrupted by " + interrupt_name(stop_signal) + " at t = " +
                            common::format_number(simulation.time()) + " s";
  }
  telemetry::write_telemetry_csv(telemetry, dir / "telemetry.csv");
  common::write_atomically(dir / "scenario.toml", scenario::scenario_to_toml(scenario));
  const telemetry::RunMetrics metrics = telemetry::compute_metrics(telemetry, scenario.actuators.limits.stern.angle_limit);
  common::write_atomically(dir / "metrics.json", telemetry::metrics_json(metrics));
  print_summary(scenario, simulation, telemetry::summarize(telemetry), wall, dir);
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
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scenario; write DIR/telemetry.csv and DIR/scenario.toml");
  cmd->add_option("scenario", opt->scenario, "scenario file, or the name of a shipped one (see `divesim scenarios`)")
      ->required();
  cmd->add_option("-o,--output", opt->output, "output directory (created if missing)")->required();
  cmd->add_flag("-q,--quiet", opt->quiet, "no progress display on stderr");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace divesim::app
