// divesim render SCENARIO -o DIR: simulate (or replay DIR's or another telemetry.csv with --from), then
// write the run's files (telemetry.csv, scenario.toml, metrics.json: sim/run_output.hpp), the figure set
// (PNG) and dive.mp4 rendered offscreen with OSMesa. Wiring only: the work is in engine/render
// (run_video_job: the scene of the run; render_dive_video, write_plots) and engine/sim (Simulation, run
// output).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "app/graphics_module.hpp"
#include "app/interrupt.hpp"
#include "app/simulate.hpp"
#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/number_format.hpp"
#include "render/dive_video.hpp"
#include "render/gl_loader.hpp"
#include "render/osmesa_context.hpp"
#include "render/plots.hpp"
#include "render/run_video.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/closed_loop_source.hpp"
#include "sim/run_output.hpp"
#include "sim/simulation.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::app {
namespace {

struct RenderOptions {
  std::string scenario;
  std::string output;
  std::string from;
  std::string size = "1280x720";
  double fps = 30.0;
  std::string camera = "chase";
  std::optional<double> t0, t1;
  bool frames = false;
  bool frames_only = false;
  int msaa = 0;
  double speed = 0.0;
  std::string preset = "veryfast";
  bool no_plots = false;
  bool quiet = false;
};

void print_line(bool quiet, const std::string& text) {
  if (!quiet) std::cout << text << "\n";
}

// A replay's sea comes from its scenario: the one named on the command line, else the scenario.toml
// that `divesim run` and `render` write beside telemetry.csv (the resolved input, seed included, so
// the same wave phases). Without either the surface is drawn calm, and the user is told.
std::optional<scenario::Scenario> replay_scenario(const RenderOptions& opt,
                                                  std::optional<scenario::Scenario> given) {
  if (given) return given;
  const auto beside = std::filesystem::path(opt.from).parent_path() / "scenario.toml";
  if (std::filesystem::exists(beside)) {
    print_line(opt.quiet, "scenario   " + beside.string() + " (beside the telemetry: its waves and seabed)");
    return scenario::load_scenario(beside);
  }
  return std::nullopt;
}

// Drops the samples after t and marks the telemetry incomplete with the reason.
void cut_at(telemetry::Telemetry& telemetry, double t, const std::string& reason) {
  auto& samples = telemetry.samples;
  samples.erase(std::upper_bound(samples.begin(), samples.end(), t,
                                 [](double time, const telemetry::Sample& s) { return time < s.t; }),
                samples.end());
  telemetry.complete = false;
  telemetry.stop_reason = reason;
}

void render(const RenderOptions& opt) {
  install_interrupt_handlers();
  // All input is checked before anything is written.
  const VideoSize size = parse_video_size("render", opt.size);
  if (!(opt.fps > 0.0 && opt.fps <= 240.0))
    bad_input("render", "--fps: expected (0, 240], got " + std::to_string(opt.fps));
  const auto camera = render::parse_camera_mode(opt.camera);
  if (!camera)
    bad_input("render", "--camera: expected chase, side, orbit or fixed, got '" + opt.camera + "'");
  if (opt.msaa != 0 && opt.msaa != 1 && opt.msaa != 2 && opt.msaa != 4) {
    bad_input("render", "--msaa: expected 0, 2 or 4 samples, got " + std::to_string(opt.msaa));
  }
  if (opt.speed < 0.0)
    bad_input("render", "--speed: expected a positive number of sim seconds per video second");
  if (opt.t0 && opt.t1 && !(*opt.t1 > *opt.t0)) bad_input("render", "--t1 must be later than --t0");
  if (opt.scenario.empty() && opt.from.empty())
    bad_input("render", "give a SCENARIO to simulate, or --from telemetry.csv");

  std::optional<scenario::Scenario> scenario;
  if (!opt.scenario.empty()) scenario = scenario::load_scenario(resolve_scenario(opt.scenario));
  std::optional<telemetry::Telemetry> replay;
  if (!opt.from.empty()) {
    replay = telemetry::read_telemetry_csv(opt.from);
    scenario = replay_scenario(opt, std::move(scenario));
  }

  const std::filesystem::path dir = output_dir(opt.output, scenario ? scenario->name : replay->scenario);
  try {
    common::ensure_writable_directory(dir);
  } catch (const common::OutputError& e) {
    bad_input("render", e.what());
  }

  // Telemetry: replayed, or simulated now and written like `divesim run` does.
  telemetry::Telemetry telemetry;
  bool stopped_early = false;
  if (replay) {
    telemetry = std::move(*replay);
    sim::describe_registered_controller(telemetry);  // which signals explain it, which are flags
    print_line(opt.quiet,
               "replaying  " + opt.from + " (" + std::to_string(telemetry.samples.size()) + " samples)");
    if (!scenario)
      print_line(opt.quiet, "surface    calm: no scenario given and no scenario.toml beside the telemetry");
  } else {
    sim::Simulation simulation(*scenario);
    const bool tty = !opt.quiet && ::isatty(STDERR_FILENO);
    SimulatedRun result = simulate(simulation, "simulating " + scenario->name, tty);
    stopped_early = result.status == sim::RunStatus::Failed;
    const int stop_signal = result.stop_signal;
    telemetry = std::move(result.telemetry);
    // Interrupted before any frame: keep what was simulated, as `divesim run` does, and render nothing.
    if (stop_signal != 0) telemetry.stop_reason += " (while simulating; no video)";
    sim::write_run_output(dir, *scenario, telemetry);
    print_line(opt.quiet, "simulated  " + scenario->name + ": " + std::to_string(telemetry.samples.size()) +
                              " samples -> " + (dir / "telemetry.csv").string());
    if (stop_signal != 0) {
      std::cerr << "divesim render: " << telemetry.stop_reason
                << "\n(telemetry.csv holds the samples up to then and is marked complete: false)\n";
      throw Exit(kExitInterrupted);
    }
  }
  if (telemetry.samples.size() < 2) {
    std::cerr << "divesim render: the telemetry has fewer than two samples; nothing to render\n";
    throw Exit(kExitFailure);
  }

  // One offscreen context for figures and video; the renderer draws into its own framebuffers, so the
  // context's own buffer can stay tiny.
  render::reserve_cores_for_encoder(render::VideoEncoding{}.threads);
  render::OsmesaContext context(16, 16);
  const render::GlInfo gl = render::load_gl(context);
  if (opt.msaa > gl.max_samples) {
    bad_input("render", "--msaa " + std::to_string(opt.msaa) + ": this GL (" + gl.renderer +
                            ") allows at most " + std::to_string(gl.max_samples));
  }

  if (!opt.no_plots) {
    const auto figures = render::write_plots(telemetry, dir);
    std::string names;
    for (const auto& f : figures) names += (names.empty() ? "" : ", ") + f.filename().string();
    print_line(opt.quiet, "figures    " + names);
  }

  // The scene (seabed, waves), cameras and clock of the run, as the snapshot goldens draw them.
  render::DiveVideoJob job = render::run_video_job(scenario ? &*scenario : nullptr);
  if (!opt.frames_only) job.video = dir / "dive.mp4";
  if (opt.frames || opt.frames_only) job.frames_dir = dir / "frames";
  job.frame.width = size.width;
  job.frame.height = size.height;
  job.frame.msaa = opt.msaa;
  job.fps = opt.fps;
  job.speed = opt.speed;
  job.t0 = opt.t0;
  job.t1 = opt.t1;
  job.camera = *camera;
  job.encoding.preset = opt.preset;
  job.progress = !opt.quiet;
  job.stop_requested = [] { return interrupt_signal() != 0; };
  render::DiveVideoResult result;
  try {
    result = render::render_dive_video(telemetry, job);
  } catch (const std::invalid_argument& e) {
    bad_input("render", e.what());
  }
  char line[256];
  std::snprintf(line, sizeof(line),
                "video      %zu frames of %dx%d at %g fps, %.1f s of sim time per video second "
                "(%.1f s of video) in %.1f s wall (%.1f frames/s)",
                result.frames, size.width, size.height, opt.fps, result.speed, result.video_seconds,
                result.wall_s,
                result.wall_s > 0.0 ? static_cast<double>(result.frames) / result.wall_s : 0.0);
  print_line(opt.quiet, line);
  if (result.video_written) print_line(opt.quiet, "           " + job.video.string());
  if (result.frames_written)
    print_line(opt.quiet, "           " + result.frames_dir.string() + "/frame_*.png");
  if (result.stopped) {
    const int sig = interrupt_signal();
    std::cerr << "divesim render: interrupted by " << interrupt_name(sig)
              << ": the video ends at t = " << common::format_number(result.last_frame_t) << " s after "
              << result.frames << " frames\n";
    if (!replay) {
      // The telemetry written beside it ends where the video does, marked as cut short. A replayed
      // file is input and is left alone.
      cut_at(telemetry, result.last_frame_t,
             "interrupted by " + interrupt_name(sig) +
                 " at t = " + common::format_number(result.last_frame_t) + " s (while rendering)");
      sim::write_run_output(dir, *scenario, telemetry);
      std::cerr
          << "(telemetry.csv and metrics.json end there too; the telemetry is marked complete: false)\n";
    }
    throw Exit(kExitInterrupted);
  }
  if (stopped_early || !telemetry.complete) {
    std::cerr << "divesim render: the simulation stopped early: " << telemetry.stop_reason << "\n";
    throw Exit(kExitIncomplete);
  }
}

}  // namespace

void register_render(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", kRenderDescription);
  cmd->add_option("scenario", opt->scenario,
                  "scenario file, or the name of a shipped one; optional with --from (then its seabed and "
                  "waves are drawn; "
                  "default: the scenario.toml beside the telemetry)");
  cmd->add_option("-o,--output", opt->output, kOutputHelp);
  cmd->add_option("--from", opt->from, "render this telemetry.csv instead of simulating");
  cmd->add_option("--size", opt->size, "video size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  cmd->add_option("--fps", opt->fps, "video frames per second")->capture_default_str();
  cmd->add_option("--camera", opt->camera, "chase, side (the thesis' x-z view), orbit or fixed")
      ->capture_default_str();
  cmd->add_option("--t0", opt->t0, "first sim time to show [s] (default: the start)");
  cmd->add_option("--t1", opt->t1, "last sim time to show [s] (default: the end)");
  cmd->add_flag("--frames", opt->frames, "also write every frame as DIR/frames/frame_NNNNN.png");
  cmd->add_flag("--frames-only", opt->frames_only, "write PNG frames instead of dive.mp4");
  cmd->add_option("--msaa", opt->msaa, "multisample anti-aliasing samples: 0 (off, fastest), 2 or 4")
      ->capture_default_str();
  cmd->add_option("--speed", opt->speed,
                  "sim seconds per video second (default: so the span lasts about 50 s, at least real time)");
  cmd->add_option("--preset", opt->preset, "x264 preset (ultrafast ... veryslow)")->capture_default_str();
  cmd->add_flag("--no-plots", opt->no_plots, "skip the PNG figures");
  cmd->add_flag("-q,--quiet", opt->quiet, "no progress bar or summary");
  cmd->callback([opt] { render(*opt); });
}

}  // namespace divesim::app
