#include "render/frame_renderer.hpp"

#include "render/uncovered_area.hpp"

namespace divesim::render {

FrameRenderer::FrameRenderer(const FrameSettings& settings)
    : settings_(settings),
      target_(settings.width, settings.height, settings.msaa),
      scene_(settings.scene),
      hud_(settings.height) {}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::render(const Timeline& timeline, double t, const CameraSettings& camera,
                           double animation_time_s, float dt) {
  target_.bind_for_drawing();
  SceneInput input;
  input.timeline = &timeline;
  input.now = timeline.at(t);
  input.propeller_angle = timeline.propeller_angle(t);
  input.camera = camera_pose(camera, input.now);
  input.animation_time_s = animation_time_s;
  input.width = settings_.width;
  input.height = settings_.height;
  const HudLayout layout = hud_.layout(timeline, input.now, settings_.width, settings_.height);
  input.panels = layout.opaque_panels();
  std::vector<PixelRect> covered;
  for (const auto& panel : input.panels) covered.push_back(panel.rect);
  input.open_areas = uncovered_area(settings_.width, settings_.height, covered);
  const auto labels = scene_.draw(input);
  hud_.draw(timeline, input.now, labels, layout, settings_.hud, settings_.width, settings_.height, dt);
  target_.resolve();
}

void FrameRenderer::read_rgb(std::vector<std::uint8_t>& rgb) const {
  target_.read_rgb(rgb);
}

void FrameRenderer::read_rgbx(std::vector<std::uint8_t>& rgbx) const {
  target_.read_rgbx(rgbx);
}

}  // namespace divesim::render
