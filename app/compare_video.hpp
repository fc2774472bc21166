// `divesim compare --render`: what the executable hands the graphics module (app/graphics_module.hpp)
// once every controller has run: the runs, and the video's settings. The module writes DIR/compare.mp4
// (every vehicle in the same water, render/fleet.hpp) and the overlaid figures DIR/compare_*.png
// (render/comparison_figures.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "telemetry/metrics.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::app {

struct CompareVideoOptions {
  int width = 1280, height = 720;  // checked by parse_video_size
  double fps = 30.0;
  double speed = 0.0;  // sim seconds per video second; 0: render::default_video_speed
  std::string camera = "chase";
  std::string preset = "veryfast";
  bool quiet = false;
};

struct CompareVideoRun {
  std::string controller;
  telemetry::Telemetry telemetry;
  telemetry::RunMetrics metrics;
};

struct CompareVideo {
  std::filesystem::path dir;
  const scenario::Scenario* scenario = nullptr;  // the compared scenario (seabed, waves)
  std::vector<CompareVideoRun> runs;
  CompareVideoOptions options;
};

// In the graphics module (app/compare_render.cpp), reached through its table: the options' problem in
// words ("" when none), and the figures and video of the runs (an ExitStatus).
std::string check_compare_video(const CompareVideoOptions& options);
int render_compare_video(const CompareVideo& video);

}  // namespace divesim::app
