// The divesim-graphics module: `divesim render`, `divesim gui`, the video of `divesim compare --render`,
// the sweep's envelope figures and the Bode figure of `divesim linearize`, the parts of divesim that
// need GL (OSMesa and with it Mesa's LLVM, GLFW, X11). The divesim executable holds the simulation
// commands only and loads the module with dlopen when a command needs it, so `divesim run`, `compare`,
// `sweep --shard`, `--version` ... start without any GL library.
//
// The module is built from the same sources as the executable and resolves the core's symbols (the
// simulation, the CLI helpers, the interrupt flag) from it: the executable exports them (CMake
// ENABLE_EXPORTS) and holds every object of the core libraries, so there is one copy of each global.
// What crosses the boundary is therefore ordinary C++ (CLI::App, std::filesystem::path, sweep
// records); the table below carries the sizes that catch a module from another build.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}
namespace divesim::sweep {
struct SweepPlan;
struct RunRecord;
}  // namespace divesim::sweep
namespace divesim::render {
struct BodeFigure;
}

namespace divesim::app {

struct CompareVideoOptions;  // app/compare_video.hpp
struct CompareVideo;

// The one-line descriptions in `divesim --help`; the executable lists the commands with them without
// loading the module, which registers the commands with all their options under the same text.
inline constexpr const char* kRenderDescription =
    "Simulate a scenario (or replay a telemetry.csv) and write telemetry.csv, metrics.json, figures and "
    "dive.mp4";
inline constexpr const char* kGuiDescription =
    "Open a window with a live dive: 3D view, strip charts, controller tuning, saving (needs a display)";

// The module's file name, and where the executable looks for it: DIVESIM_MODULE_DIR when set, else
// beside the executable (the build tree), else <exe>/../lib/divesim (installed: bin/divesim).
inline constexpr const char* kGraphicsModuleFile = "divesim-graphics.so";
inline constexpr const char* kGraphicsModuleInstallDir = "lib/divesim";
// The C symbol the module exports: `const GraphicsModule* divesim_graphics_module()`.
inline constexpr const char* kGraphicsModuleEntry = "divesim_graphics_module";

// Raised whenever the table below changes meaning.
inline constexpr int kGraphicsModuleAbi = 2;

struct GraphicsModule {
  int abi = 0;                      // kGraphicsModuleAbi of the module's build
  const char* version = "";         // DIVESIM_VERSION of the module's build
  std::size_t cli_app_size = 0;     // sizeof(CLI::App), sizeof(sweep::RunRecord) in the module's build:
  std::size_t run_record_size = 0;  // a mismatch is a module from another build or compiler
  void (*register_render)(CLI::App& app) = nullptr;  // adds `divesim render`
  void (*register_gui)(CLI::App& app) = nullptr;     // adds `divesim gui`; null when built without GLFW
  // Draws DIR/envelope_depth.png and DIR/envelope_pitch.png offscreen and returns their paths.
  std::vector<std::filesystem::path> (*write_envelope_figures)(
      const std::filesystem::path& dir, const sweep::SweepPlan& plan,
      std::span<const sweep::RunRecord> records) = nullptr;
  // `divesim compare --render`: the options' problem in words ("" when they are fine), checked before
  // anything runs; then the video and figures of the runs. Return an exit status (ExitStatus); the
  // render prints its own messages.
  std::string (*check_compare_video)(const CompareVideoOptions& options) = nullptr;
  int (*render_compare_video)(const CompareVideo& video) = nullptr;
  std::size_t compare_video_size = 0;  // sizeof(CompareVideo) in the module's build
  // Draws the Bode figure (render/bode_plot_data.hpp) offscreen into file.
  void (*write_bode_figure)(const std::filesystem::path& file, const render::BodeFigure& figure) = nullptr;
};

// The loaded module, loading it on first use. When it is missing, unloadable or from another build,
// prints "divesim COMMAND: ..." on stderr naming the paths tried and returns nullptr.
const GraphicsModule* load_graphics_module(std::string_view command);

// Adds `divesim render` and `divesim gui` to app. When command (the subcommand named on the command
// line) is one of them, the module is loaded and registers the real command; otherwise only the
// description is registered, for --help. Returns kExitOk, or kExitFailure when the module is needed
// and cannot be loaded (the message is printed).
int register_graphics_commands(CLI::App& app, std::string_view command);

}  // namespace divesim::app
