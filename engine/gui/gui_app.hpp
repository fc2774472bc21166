// `divesim gui`: a live dive in a GLFW window. The 3D view is the video renderer's scene (one code path
// with `divesim render`), drawn into its framebuffer and blitted into the window; ImGui draws the side
// panel and the strip charts over the rest. A --script file can drive everything a person can.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "scenario/scenario.hpp"

namespace divesim::gui {

struct GuiOptions {
  int width = 1280, height = 720;  // window size [px]
  std::optional<std::filesystem::path> script;
  std::string speed = "realtime";  // RunPace::parse
  std::string camera = "chase";
  bool print_fps = false;  // frames per second on stdout at the end
  bool hidden = false;     // no visible window (benchmarks)
};

// There is no display to open a window on, or GLFW could not open one there.
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A script action that the session refused (unknown parameter, value out of range, unwritable file).
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GuiResult {
  std::size_t frames = 0;
  double wall_s = 0.0;  // from the first frame to the last
  double frames_per_second = 0.0;
  // CPU time of the whole process over the same frames, llvmpipe's raster threads included: the cost
  // of a frame on a shared machine, where the wall-clock rate depends on what else runs.
  double cpu_s = 0.0;
  std::string gl_renderer;
};

// Runs until the window is closed or the script quits. Throws NoDisplayError, ScriptError, or
// sim::InputError for a bad script.
GuiResult run_gui(const scenario::Scenario& scenario, const GuiOptions& options);

}  // namespace divesim::gui
