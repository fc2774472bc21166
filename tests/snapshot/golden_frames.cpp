#include "golden_frames.hpp"

#include <algorithm>
#include <memory>

#include "common/number_format.hpp"
#include "render/dive_video.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl_loader.hpp"
#include "render/osmesa_context.hpp"
#include "render/timeline.hpp"

namespace divesim::snapshot {

std::vector<FramePlan> frame_plan(double duration) {
  const auto plan = [](render::CameraMode camera, double t) {
    return FramePlan{render::to_string(camera) + "_t" + common::format_number(t), camera, t};
  };
  return {plan(render::CameraMode::chase, duration / 2.0), plan(render::CameraMode::side, duration),
          plan(render::CameraMode::fixed, std::min(15.0, duration))};
}

std::string ensure_offscreen_gl() {
  // One context for the whole process: glad's pointers are process-wide (render/gl_loader.hpp).
  static std::unique_ptr<render::OsmesaContext> context;
  static std::string renderer;
  if (!context) {
    context = std::make_unique<render::OsmesaContext>(16, 16);
    renderer = render::load_gl(*context).renderer;
  }
  return renderer;
}

RgbImage render_golden_frame(const scenario::Scenario& scenario, const telemetry::Telemetry& telemetry,
                             const FramePlan& plan) {
  ensure_offscreen_gl();
  render::FrameSettings settings;
  settings.width = kFrameWidth;
  settings.height = kFrameHeight;
  // As `divesim render`: the scenario's seabed when it has one (the scene falls back to a visual floor).
  settings.scene.seabed_depth_m = scenario.physics.seabed ? scenario.physics.seabed_depth : 0.0;
  settings.scene.vehicle_shape = scenario.vehicle.shape;
  render::FrameRenderer renderer(settings);

  const double span = telemetry.samples.back().t - telemetry.samples.front().t;
  const double video_speed = render::default_video_speed(span);
  const render::Timeline timeline(telemetry, video_speed);
  render::CameraSettings camera;
  camera.mode = plan.camera;
  camera.tripod = render::tripod_for(timeline.at(timeline.start_time()));
  // The frame's video time drives caustics and ripples, as in a video of the whole run.
  const double video_time = (plan.t - timeline.start_time()) / video_speed;
  renderer.render(timeline, plan.t, camera, video_time, 1.0F / 30.0F);
  RgbImage image{kFrameWidth, kFrameHeight, {}};
  renderer.read_rgb(image.rgb);
  return image;
}

}  // namespace divesim::snapshot
