// The golden frames of a run: which times and cameras (frame_plan), and rendering them into 320x180 RGB
// with an offscreen OSMesa context through the job `divesim render` runs (render::run_video_job: the
// scenario's seabed and waves; render::render_video_frame: the video's span, speed, camera and clock),
// so a golden is the frame `divesim render SCENARIO --frames-only --size 320x180` writes at that time.
#pragma once

#include <string>
#include <vector>

#include "image_diff.hpp"
#include "render/camera.hpp"
#include "scenario/scenario.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::snapshot {

inline constexpr int kFrameWidth = 320, kFrameHeight = 180;

struct FramePlan {
  std::string name;  // file stem: <camera>_t<seconds>
  render::CameraMode camera = render::CameraMode::chase;
  double t = 0.0;  // sim time [s]
};

// Three views of every run: the 3/4 chase camera half way, the thesis' side view at the end, the tripod
// beside the start while the vehicle is still close (15 s, or the end of a shorter run).
std::vector<FramePlan> frame_plan(double duration);

// Creates the process's OSMesa context on first use; returns GL_RENDERER (e.g. "llvmpipe (LLVM 15.0.6, 256
// bits)").
std::string ensure_offscreen_gl();

// Renders one planned frame of a run (a fresh renderer each call, so no frame depends on another).
RgbImage render_golden_frame(const scenario::Scenario& scenario, const telemetry::Telemetry& telemetry,
                             const FramePlan& plan);

}  // namespace divesim::snapshot
