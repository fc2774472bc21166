#include "golden_frames.hpp"

#include <algorithm>
#include <memory>

#include "common/number_format.hpp"
#include "render/dive_video.hpp"
#include "render/gl_loader.hpp"
#include "render/osmesa_context.hpp"
#include "render/run_video.hpp"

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
  // The job `divesim render` runs for this scenario (its seabed and waves, the whole run at the default
  // speed and 30 fps), at the golden size without MSAA; the frame is the one its video shows at plan.t.
  render::DiveVideoJob job = render::run_video_job(&scenario);
  job.frame.width = kFrameWidth;
  job.frame.height = kFrameHeight;
  job.frame.msaa = 0;
  job.camera = plan.camera;
  RgbImage image{kFrameWidth, kFrameHeight, {}};
  render::render_video_frame(telemetry, job, plan.t, image.rgb);
  return image;
}

}  // namespace divesim::snapshot
