// divesim compare SCENARIO --controllers a,b,c -o DIR: the same closed-loop scenario once per
// controller; DIR/<controller>/ gets telemetry.csv, metrics.json and scenario.toml, and a table
// of the step-response figures goes to stdout. The scenario's tuning parameters belong to its own
// controller (a "gamma" of one MRAC is not another's); the others run with their defaults. Its
// nominal-model parameters (M_uw, BG_B, ...) describe what the controllers are told about the
// vehicle, so they carry over to every controller that has them.
//
// With --render the graphics module (app/compare_video.hpp) then draws DIR/compare.mp4, every
// controller's vehicle diving in the same water, and DIR/compare_*.png, one figure per quantity with
// every controller's curve; without it no graphics library is loaded.
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "app/compare_video.hpp"
#include "app/graphics_module.hpp"
#include "app/interrupt.hpp"
#include "app/metrics_report.hpp"
#include "app/simulate.hpp"
#include "common/atomic_file.hpp"
#include "common/suggest.hpp"
#include "control/registry.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/closed_loop_source.hpp"
#include "sim/run_output.hpp"
#include "sim/simulation.hpp"

namespace divesim::app {
namespace {

struct CompareOptions {
  std::string scenario;
  std::vector<std::string> controllers;
  std::string output;
  bool render = false;
  std::string size = "1280x720";
  CompareVideoOptions video;
};

// The graphics module for --render, loaded and the video options checked before anything runs; null
// without --render.
const GraphicsModule* video_module(CompareOptions& opt) {
  if (!opt.render) return nullptr;
  const VideoSize size = parse_video_size("compare", opt.size);
  opt.video.width = size.width;
  opt.video.height = size.height;
  if (!(opt.video.fps > 0.0 && opt.video.fps <= 240.0))
    bad_input("compare", "--fps: expected (0, 240], got " + std::to_string(opt.video.fps));
  if (opt.video.speed < 0.0)
    bad_input("compare", "--speed: expected a positive number of sim seconds per video second");
#ifdef DIVESIM_HAVE_RENDER
  const GraphicsModule* module = load_graphics_module("compare");
  if (module == nullptr) throw Exit(kExitFailure);
  if (module->check_compare_video == nullptr || module->render_compare_video == nullptr) {
    std::cerr << "divesim compare: the graphics module lacks the comparison video (it was built with other "
                 "options than this divesim)\n";
    throw Exit(kExitFailure);
  }
  if (const std::string problem = module->check_compare_video(opt.video); !problem.empty())
    bad_input("compare", problem);
  return module;
#else
  bad_input("compare", "--render: this divesim was built without rendering (DIVESIM_RENDER=OFF)");
#endif
}

std::string last_part(const std::string& name) {
  return name.substr(name.rfind('.') + 1);
}

// The nominal-model values of `params` (matched by the last part of the name, so "inner.BG_B"
// feeds "BG_B"), mapped onto the parameters of controller `name` that have the same meaning.
std::map<std::string, double> carried_model_parameters(const std::map<std::string, double>& params,
                                                       const std::string& name,
                                                       const std::filesystem::path& rule_base) {
  const auto model_names = sim::nominal_model_parameters(model::VehicleParams{});
  std::map<std::string, double> model_values;
  for (const auto& [key, value] : params)
    if (model_names.contains(last_part(key))) model_values[last_part(key)] = value;
  std::map<std::string, double> out;
  if (model_values.empty()) return out;
  const auto probe = control::create_controller(name, {}, control::ControllerFiles{rule_base});
  for (const auto& info : probe->parameters())
    if (const auto it = model_values.find(last_part(info.name)); it != model_values.end())
      out[info.name] = it->second;
  return out;
}

// The scenario for one controller, checked the way load_scenario checks [control].
scenario::Scenario scenario_for(const scenario::Scenario& base, const std::string& name) {
  std::vector<std::string> names;
  const control::ControllerDescription* found = nullptr;
  const auto registered = control::registered_controllers();
  for (const auto& d : registered) {
    names.push_back(d.name);
    if (d.name == name) found = &d;
  }
  if (!found) {
    const std::string message = "unknown controller '" + name + "'" + common::did_you_mean(name, names);
    bad_input("compare", message + " (`divesim controllers` lists them)");
  }
  if (found->role == control::ControllerRole::DepthOuter)
    bad_input("compare",
              "'" + name + "' only turns depth into a pitch command; compare a cascade such as fuzzy_mrac");
  if (found->role == control::ControllerRole::Pitch && base.reference.pitch.empty())
    bad_input("compare", "'" + name + "' is a pitch loop and the scenario has no [[reference.pitch]]");
  if (found->role != control::ControllerRole::Pitch && base.reference.depth.empty())
    bad_input("compare", "'" + name + "' is a depth controller and the scenario has no [[reference.depth]]");
  scenario::Scenario s = base;
  if (s.control->controller != name) {
    s.control->controller = name;
    s.control->params = carried_model_parameters(base.control->params, name, base.control->rule_base);
  }
  return s;
}

void compare(CompareOptions& opt) {
  install_interrupt_handlers();
  const scenario::Scenario base = scenario::load_scenario(resolve_scenario(opt.scenario));
  if (!base.control)
    bad_input("compare",
              base.source.string() + " is open loop: compare needs a [control] and a [reference] section");
  if (opt.controllers.empty()) bad_input("compare", "--controllers needs at least one name");
  std::vector<scenario::Scenario> runs;
  for (const auto& name : opt.controllers) runs.push_back(scenario_for(base, name));
  const GraphicsModule* module = video_module(opt);
  const std::filesystem::path dir = output_dir(opt.output, base.name);
  try {
    common::ensure_writable_directory(dir);
    for (const auto& name : opt.controllers) common::ensure_writable_directory(dir / name);
  } catch (const common::OutputError& e) {
    bad_input("compare", e.what());
  }

  std::cout << "scenario " << base.name << ": " << base.description << "\n";
  if (!base.control->params.empty())
    std::cout << "(its tuning parameters apply to " << base.control->controller
              << " only; the others run with their defaults; nominal-model parameters carry over)\n";
  std::vector<ComparisonRow> rows;
  CompareVideo video{dir, &base, {}, opt.video};
  bool all_complete = true;
  for (const auto& s : runs) {
    const std::string& name = s.control->controller;
    std::cerr << "running " << name << " ...\n";
    sim::Simulation simulation(s);
    SimulatedRun result = simulate(simulation, name, false);
    const telemetry::RunMetrics metrics = sim::write_run_output(dir / name, s, result.telemetry);
    if (result.stop_signal != 0) {
      std::cerr << "divesim compare: " << name << " " << result.telemetry.stop_reason
                << "\n(its telemetry.csv holds the samples up to then and is marked complete: false)\n";
      throw Exit(kExitInterrupted);
    }
    if (result.status == sim::RunStatus::Failed) {
      std::cerr << "divesim compare: " << name << " stopped early: " << result.telemetry.stop_reason << "\n";
      all_complete = false;
    }
    rows.push_back({metrics, result.wall_s});
    if (module != nullptr) video.runs.push_back({name, std::move(result.telemetry), metrics});
  }
  std::cout << comparison_table(rows);
  std::cout << "outputs in " << dir.string() << "/<controller>/{telemetry.csv,metrics.json,scenario.toml}\n";
  if (module != nullptr) {
    if (const int status = module->render_compare_video(video); status != kExitOk) throw Exit(status);
  }
  if (!all_complete) throw Exit(kExitIncomplete);
}

}  // namespace

void register_compare(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Run one closed-loop scenario with several controllers; print their step-response figures (--render: "
      "also one video of all of them in the same water, and one figure per quantity with every controller)");
  cmd->add_option("scenario", opt->scenario, "closed-loop scenario file, or the name of a shipped one")
      ->required();
  cmd->add_option("-c,--controllers", opt->controllers,
                  "comma-separated controller names (see `divesim controllers`)")
      ->required()
      ->delimiter(',');
  cmd->add_option("-o,--output", opt->output,
                  "output directory, one sub-directory per controller (default: out/<scenario name>)");
  CLI::Option* render = cmd->add_flag(
      "--render", opt->render,
      "also write DIR/compare.mp4 (every controller's vehicle in the same water from the same start, drawn "
      "side by side, in the picture only; depth and pitch charts; their t90 and "
      "overshoot at the end) and DIR/compare_{depth,pitch,stern_plane,heave_rate,speed}.png");
  cmd->add_option("--size", opt->size, "video size WIDTHxHEIGHT (even numbers)")
      ->capture_default_str()
      ->needs(render);
  cmd->add_option("--fps", opt->video.fps, "video frames per second")->capture_default_str()->needs(render);
  cmd->add_option("--camera", opt->video.camera, "chase, side, orbit or fixed, framing all the vehicles")
      ->capture_default_str()
      ->needs(render);
  cmd->add_option("--speed", opt->video.speed,
                  "sim seconds per video second (default: so the run lasts about 50 s, at least "
                  "real time)")
      ->needs(render);
  cmd->add_option("--preset", opt->video.preset, "x264 preset (ultrafast ... veryslow)")
      ->capture_default_str()
      ->needs(render);
  cmd->add_flag("-q,--quiet", opt->video.quiet, "no progress bar or video summary")->needs(render);
  cmd->callback([opt] { compare(*opt); });
}

}  // namespace divesim::app
