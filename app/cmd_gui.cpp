// divesim gui [SCENARIO]: the live dive window (engine/gui). Wiring only: options, the scenario, and the
// messages for a missing display or a failed script.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "app/graphics_module.hpp"
#include "gui/gui_app.hpp"
#include "scenario/scenario_file.hpp"

namespace divesim::app {
namespace {

struct GuiCommandOptions {
  std::string scenario = "fuzzy_mrac_10m";
  std::string script;
  std::string size = "1280x720";
  std::string speed = "realtime";
  std::string camera = "chase";
  bool fps = false;
  bool hidden = false;
};

void run_gui_command(const GuiCommandOptions& opt) {
  static const std::regex size_pattern(R"(^([0-9]{3,4})x([0-9]{3,4})$)");
  std::smatch match;
  if (!std::regex_match(opt.size, match, size_pattern))
    bad_input("gui", "--size: expected WIDTHxHEIGHT such as 1280x720");
  gui::GuiOptions options;
  options.width = std::stoi(match[1]);
  options.height = std::stoi(match[2]);
  if (options.width < 800 || options.height < 500)
    bad_input("gui", "--size: the panels need at least 800x500");
  options.speed = opt.speed;
  options.camera = opt.camera;
  options.print_fps = opt.fps;
  options.hidden = opt.hidden;
  if (!opt.script.empty()) options.script = opt.script;

  const scenario::Scenario scenario = scenario::load_scenario(resolve_scenario(opt.scenario));
  gui::GuiResult result;
  try {
    result = gui::run_gui(scenario, options);
  } catch (const gui::NoDisplayError& e) {
    std::cerr << "divesim gui: " << e.what() << "\n";
    throw Exit(kExitFailure);
  } catch (const gui::ScriptError& e) {
    std::cerr << "divesim gui: " << e.what() << "\n";
    throw Exit(kExitBadInput);
  } catch (const std::invalid_argument& e) {
    bad_input("gui", e.what());
  }
  if (opt.fps) {
    const double cpu_ms =
        result.frames > 1 ? 1e3 * result.cpu_s / static_cast<double>(result.frames - 1) : 0.0;
    std::printf("frames %zu in %.2f s wall: %.1f frames/s, %.1f ms CPU per frame, at %dx%d (%s)\n",
                result.frames, result.wall_s, result.frames_per_second, cpu_ms, options.width, options.height,
                result.gl_renderer.c_str());
  }
}

}  // namespace

void register_gui(CLI::App& app) {
  auto opt = std::make_shared<GuiCommandOptions>();
  CLI::App* cmd = app.add_subcommand("gui", kGuiDescription);
  cmd->add_option("scenario", opt->scenario, "scenario file, or the name of a shipped one")
      ->capture_default_str();
  cmd->add_option("--script", opt->script,
                  "run the UI actions of this file (see docs/gui.md), e.g. for tests");
  cmd->add_option("--size", opt->size, "window size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--speed", opt->speed, "realtime, max (as fast as possible) or a factor such as 10")
      ->capture_default_str();
  cmd->add_option("--camera", opt->camera, "chase, side, orbit or fixed")->capture_default_str();
  cmd->add_flag("--fps", opt->fps, "print the frames per second at the end");
  cmd->add_flag("--hidden", opt->hidden, "do not show the window (benchmarks; a display is still needed)");
  cmd->callback([opt] { run_gui_command(*opt); });
}

}  // namespace divesim::app
