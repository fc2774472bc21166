// Renders a span of a recorded dive into an MP4 (and/or PNG frames): frames at fixed video times, each
// the interpolated telemetry at t0 + k * speed / fps, rendered on this thread while the sinks' threads
// encode and write. Needs a current GL context with the loader filled.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "render/camera.hpp"
#include "render/fleet.hpp"
#include "render/frame_renderer.hpp"
#include "render/video_writer.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::render {

struct DiveVideoJob {
  std::filesystem::path video;       // MP4 to write; empty: none
  std::filesystem::path frames_dir;  // PNG frames; empty: none (used as the fallback when ffmpeg is missing)
  FrameSettings frame;
  double fps = 30.0;
  double speed = 0.0;            // sim seconds per video second; <= 0: default_video_speed(span)
  std::optional<double> t0, t1;  // span of sim time [s]; default: the whole run
  CameraMode camera = CameraMode::chase;
  VideoEncoding encoding;
  bool progress = true;  // progress bar on stderr
  // Asked before every frame after the first: true ends the video there, cleanly (the encoder is
  // closed, so the MP4 is valid and shorter). For SIGINT/SIGTERM; empty: never.
  std::function<bool()> stop_requested;
};

struct DiveVideoResult {
  std::size_t frames = 0;     // rendered (fewer than planned when stopped)
  bool stopped = false;       // stop_requested ended the video early
  double last_frame_t = 0.0;  // sim time of the last rendered frame [s]
  double speed = 1.0;
  double t0 = 0.0, t1 = 0.0;
  double video_seconds = 0.0;
  bool video_written = false;
  bool frames_written = false;
  std::filesystem::path frames_dir;  // where PNG frames went (also set after an ffmpeg fallback)
  double wall_s = 0.0;
};

// Sim seconds per video second so a dive of span_s lasts about 50 s of video (a 600 s dive plays 12x,
// anything up to 50 s plays in real time).
double default_video_speed(double span_s);

// Number of frames for a span: both ends are shown.
std::size_t frame_count(double span_s, double speed, double fps);

// Throws std::invalid_argument on a bad span, sim::OutputError when output fails (no partial video is
// left under its final name). When ffmpeg cannot be started it says so on stderr and writes PNG frames
// to `frames_dir` (or video's directory / "frames") instead.
DiveVideoResult render_dive_video(const telemetry::Telemetry& telemetry, const DiveVideoJob& job);

// The same for several runs in the same water (render/fleet.hpp: colours, offsets, labels), over the
// span of all of them; the last 3 s of video (the last quarter of a shorter one) show the table of the
// runs' t90 and overshoot.
DiveVideoResult render_fleet_video(const std::vector<FleetMember>& members, const DiveVideoJob& job);

// The frame render_dive_video(telemetry, job) shows at sim time t in [t0, t1], as RGB rows (width x height
// x 3): the same span, speed, camera and video clock (video time (t - t0) / speed). Without writing a
// video: for single frames, such as the snapshot goldens. Needs a current GL context; throws
// std::invalid_argument as render_dive_video does, or when t is outside the span.
void render_video_frame(const telemetry::Telemetry& telemetry, const DiveVideoJob& job, double t,
                        std::vector<std::uint8_t>& rgb);

}  // namespace divesim::render
