#include "render/dive_video.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "render/png_sequence.hpp"
#include "render/progress.hpp"

namespace divesim::render {

double default_video_speed(double span_s) {
  return std::max(1.0, span_s / 50.0);
}

std::size_t frame_count(double span_s, double speed, double fps) {
  return static_cast<std::size_t>(std::floor(span_s * fps / speed + 1e-9)) + 1U;
}

namespace {

// The span, speed and frame count of a video of the recorded times [first, last].
DiveVideoResult plan_video(double first, double last, const DiveVideoJob& job) {
  DiveVideoResult result;
  result.t0 = std::max(job.t0.value_or(first), first);
  result.t1 = std::min(job.t1.value_or(last), last);
  if (!(result.t1 > result.t0)) {
    throw std::invalid_argument("empty time span: t0 = " + std::to_string(result.t0) +
                                " s, t1 = " + std::to_string(result.t1) + " s");
  }
  if (!(job.fps > 0.0)) throw std::invalid_argument("fps must be positive");
  result.speed = job.speed > 0.0 ? job.speed : default_video_speed(result.t1 - result.t0);
  result.frames = frame_count(result.t1 - result.t0, result.speed, job.fps);
  result.video_seconds = static_cast<double>(result.frames) / job.fps;
  return result;
}

CameraSettings video_camera(const DiveVideoJob& job, const DiveVideoResult& plan,
                            const telemetry::Sample& start) {
  CameraSettings camera;
  camera.mode = job.camera;
  camera.tripod = tripod_for(start);
  // The orbit turns once every 20 s of video whatever the playback speed.
  camera.orbit_period_s = 20.0 * plan.speed;
  return camera;
}

DiveVideoResult plan_video(const telemetry::Telemetry& telemetry, const DiveVideoJob& job) {
  if (telemetry.samples.empty()) throw std::invalid_argument("telemetry has no samples to render");
  return plan_video(telemetry.samples.front().t, telemetry.samples.back().t, job);
}

using DrawFrame = std::function<void(FrameRenderer& renderer, double t, double video_time, float dt)>;

// Renders the planned frames with draw into the job's sinks; result gets what was written.
void write_video(DiveVideoResult& result, const DiveVideoJob& job, const DrawFrame& draw) {
  std::vector<std::unique_ptr<FrameSink>> sinks;
  std::filesystem::path frames_dir = job.frames_dir;
  if (!job.video.empty()) {
    try {
      sinks.push_back(
          std::make_unique<VideoWriter>(job.video, job.frame.width, job.frame.height, job.fps, job.encoding));
      result.video_written = true;
    } catch (const EncoderUnavailable& e) {
      if (frames_dir.empty()) frames_dir = job.video.parent_path() / "frames";
      std::fprintf(stderr, "divesim: %s\ndivesim: writing PNG frames to %s instead of %s\n", e.what(),
                   frames_dir.c_str(), job.video.c_str());
    }
  }
  if (!frames_dir.empty()) {
    sinks.push_back(std::make_unique<PngSequence>(frames_dir, job.frame.width, job.frame.height));
    result.frames_written = true;
    result.frames_dir = frames_dir;
  }
  if (sinks.empty()) throw std::invalid_argument("nothing to write: neither a video nor a frames directory");

  // One frame at a time: llvmpipe's readback waits for everything queued, so drawing the next frame
  // before reading this one back gains nothing (engine/render/README.md, "Choices").
  FrameRenderer renderer(job.frame);
  std::vector<std::uint8_t> rgbx;
  Progress progress("rendering", result.frames);
  const auto dt = static_cast<float>(1.0 / job.fps);
  auto write_frame = [&](std::size_t done) {
    // The last sink may take the buffer (no copy: rgbx gets a free one of the sink's back).
    for (std::size_t k = 0; k + 1 < sinks.size(); ++k) sinks[k]->write(rgbx);
    sinks.back()->take(rgbx);
    if (job.progress) progress.update(done);
  };
  std::size_t rendered = 0;
  for (; rendered < result.frames; ++rendered) {
    // Never before the first frame: an encoder given no frames writes no valid file.
    if (rendered > 0 && job.stop_requested && job.stop_requested()) {
      result.stopped = true;
      break;
    }
    const double video_time = static_cast<double>(rendered) / job.fps;
    const double t = std::min(result.t0 + video_time * result.speed, result.t1);
    draw(renderer, t, video_time, dt);
    renderer.read_rgbx(rgbx);
    write_frame(rendered + 1);
    result.last_frame_t = t;
  }
  result.frames = rendered;
  result.video_seconds = static_cast<double>(rendered) / job.fps;
  for (auto& sink : sinks) sink->finish();
  if (job.progress) progress.finish();
  result.wall_s = progress.elapsed_s();
}

// From this sim time on, the table of results: the last 3 s of video, or the last quarter of a video
// shorter than 12 s.
double results_from(const DiveVideoResult& plan, double fps) {
  const double frames = std::min(3.0 * fps, 0.25 * static_cast<double>(plan.frames));
  return plan.t1 - frames / fps * plan.speed;
}

}  // namespace

DiveVideoResult render_dive_video(const telemetry::Telemetry& telemetry, const DiveVideoJob& job) {
  DiveVideoResult result = plan_video(telemetry, job);
  const Timeline timeline(telemetry, result.speed);
  const CameraSettings camera = video_camera(job, result, timeline.at(result.t0));
  write_video(result, job, [&](FrameRenderer& renderer, double t, double video_time, float dt) {
    renderer.render(timeline, t, camera, video_time, dt);
  });
  return result;
}

DiveVideoResult render_fleet_video(const std::vector<FleetMember>& members, const DiveVideoJob& job) {
  if (members.empty()) throw std::invalid_argument("no runs to render");
  double first = 0.0, last = 0.0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const auto& samples = members[k].telemetry->samples;
    if (samples.empty())
      throw std::invalid_argument(members[k].label + ": telemetry has no samples to render");
    first = k == 0 ? samples.front().t : std::min(first, samples.front().t);
    last = k == 0 ? samples.back().t : std::max(last, samples.back().t);
  }
  DiveVideoResult result = plan_video(first, last, job);
  // The side camera looks across the heading: there the vehicles stand apart along it, nose to tail
  // with 1.5 m between them (the hull is 4.5 m long).
  const bool side = job.camera == CameraMode::side;
  Fleet fleet(members, result.speed, side ? 6.0 : 4.0, side);
  fleet.results_from_t = results_from(result, job.fps);
  const CameraSettings camera = video_camera(job, result, fleet.timeline(0).at(result.t0));
  write_video(result, job, [&](FrameRenderer& renderer, double t, double video_time, float dt) {
    renderer.render(fleet, t, camera, video_time, dt);
  });
  return result;
}

void render_video_frame(const telemetry::Telemetry& telemetry, const DiveVideoJob& job, double t,
                        std::vector<std::uint8_t>& rgb) {
  const DiveVideoResult plan = plan_video(telemetry, job);
  if (!(t >= plan.t0 && t <= plan.t1)) {
    throw std::invalid_argument("frame time " + std::to_string(t) + " s outside the video's span [" +
                                std::to_string(plan.t0) + ", " + std::to_string(plan.t1) + "] s");
  }
  const Timeline timeline(telemetry, plan.speed);
  FrameRenderer renderer(job.frame);
  // Frame k is drawn at video time k / fps and sim time t0 + k / fps * speed: the same clock.
  renderer.render(timeline, t, video_camera(job, plan, timeline.at(plan.t0)), (t - plan.t0) / plan.speed,
                  static_cast<float>(1.0 / job.fps));
  renderer.read_rgb(rgb);
}

}  // namespace divesim::render
