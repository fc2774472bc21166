#include "render/frame_renderer.hpp"

#include <algorithm>

#include "render/gl.hpp"

namespace divesim::render {

FrameRenderer::FrameRenderer(const FrameSettings& settings)
    : settings_(settings),
      framebuffer_(settings.width, settings.height, settings.msaa),
      scene_(settings.scene),
      hud_(settings.height) {}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::render(const Timeline& timeline, double t, const CameraSettings& camera,
                           double animation_time_s, float dt, const HudOptions* hud_override) {
  framebuffer_.bind_for_drawing();
  SceneInput input;
  input.timeline = &timeline;
  input.now = timeline.at(t);
  input.propeller_angle = timeline.propeller_angle(t);
  input.camera = camera_pose(camera, input.now);
  input.animation_time_s = animation_time_s;
  input.width = settings_.width;
  input.height = settings_.height;
  const auto labels = scene_.draw(input);
  HudOptions hud = hud_override != nullptr ? *hud_override : settings_.hud;
  if (!settings_.draw_hud) hud.panels = hud.charts = false;
  hud_.draw(timeline, input.now, labels, hud, settings_.width, settings_.height, dt);
  framebuffer_.resolve();
}

void FrameRenderer::read_rgb(std::vector<std::uint8_t>& rgb) const { framebuffer_.read_rgb(rgb); }

}  // namespace divesim::render
