// The graphics module's half of `divesim compare --render` (app/compare_video.hpp): the overlaid
// figures and compare.mp4, with every controller's vehicle in the same water. Wiring only: the work is
// in engine/render (render_fleet_video, write_comparison_figures).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli_support.hpp"
#include "app/compare_video.hpp"
#include "app/interrupt.hpp"
#include "common/number_format.hpp"
#include "render/comparison_figures.hpp"
#include "render/dive_video.hpp"
#include "render/gl_loader.hpp"
#include "render/osmesa_context.hpp"
#include "render/run_video.hpp"

namespace divesim::app {
namespace {

void report(bool quiet, const std::string& text) {
  if (!quiet) std::cout << text << "\n";
}

// The step response the metrics judge the run by: depth, or pitch for a pitch loop.
const telemetry::StepResponse* judged_response(const telemetry::RunMetrics& m) {
  if (m.depth) return &*m.depth;
  if (m.pitch) return &*m.pitch;
  return nullptr;
}

std::string with_unit(double value, const char* unit) {
  return std::isfinite(value) ? fixed(value, 1) + unit : "-";
}

}  // namespace

std::string check_compare_video(const CompareVideoOptions& options) {
  if (!render::parse_camera_mode(options.camera))
    return "--camera: expected chase, side, orbit or fixed, got '" + options.camera + "'";
  return "";
}

int render_compare_video(const CompareVideo& video) {
  const CompareVideoOptions& opt = video.options;
  render::reserve_cores_for_encoder(render::VideoEncoding{}.threads);
  render::OsmesaContext context(16, 16);
  render::load_gl(context);

  std::vector<render::ComparedRun> compared;
  std::vector<render::FleetMember> members;
  for (std::size_t k = 0; k < video.runs.size(); ++k) {
    const CompareVideoRun& run = video.runs[k];
    compared.push_back({run.controller, &run.telemetry});
    const telemetry::StepResponse* response = judged_response(run.metrics);
    members.push_back({&run.telemetry, run.controller, render::fleet_colour(k),
                       response ? with_unit(response->rise_time, " s") : "-",
                       response ? with_unit(response->overshoot, " %") : "-"});
  }
  std::string names;
  for (const auto& figure : render::write_comparison_figures(compared, video.dir))
    names += (names.empty() ? "" : ", ") + figure.file.filename().string();
  report(opt.quiet, "figures    " + names);

  // The scenario's seabed and waves, as divesim render draws them.
  render::DiveVideoJob job = render::run_video_job(video.scenario);
  job.video = video.dir / "compare.mp4";
  job.frame.width = opt.width;
  job.frame.height = opt.height;
  job.fps = opt.fps;
  job.speed = opt.speed;
  job.camera = *render::parse_camera_mode(opt.camera);
  job.encoding.preset = opt.preset;
  job.progress = !opt.quiet;
  job.stop_requested = [] { return interrupt_signal() != 0; };
  render::DiveVideoResult result;
  try {
    result = render::render_fleet_video(members, job);
  } catch (const std::invalid_argument& e) {
    bad_input("compare", e.what());
  }
  char line[256];
  std::snprintf(line, sizeof(line),
                "video      %zu vehicles, %zu frames of %dx%d at %g fps, %.1f s of sim time per video second "
                "in %.1f s wall",
                members.size(), result.frames, opt.width, opt.height, opt.fps, result.speed, result.wall_s);
  report(opt.quiet, line);
  if (result.video_written) report(opt.quiet, "           " + job.video.string());
  if (result.frames_written) report(opt.quiet, "           " + result.frames_dir.string() + "/frame_*.png");
  if (result.stopped) {
    std::cerr << "divesim compare: interrupted by " << interrupt_name(interrupt_signal())
              << ": the video ends at t = " << common::format_number(result.last_frame_t) << " s after "
              << result.frames << " frames (the runs' outputs are complete)\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace divesim::app
