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
  SceneInput input;
  input.timeline = &timeline;
  input.now = timeline.at(t);
  input.propeller_angle = timeline.propeller_angle(t);
  input.camera = camera_pose(camera, input.now);
  input.animation_time_s = animation_time_s;
  const HudLayout layout = hud_.layout(timeline, input.now, settings_.width, settings_.height);
  compose(input, layout, [&](const std::vector<ScreenLabel>& labels) {
    hud_.draw(timeline, input.now, labels, layout, settings_.hud, settings_.width, settings_.height, dt);
  });
}

void FrameRenderer::render(const Fleet& fleet, double t, const CameraSettings& camera,
                           double animation_time_s, float dt) {
  SceneInput input;
  std::vector<Eigen::Vector3d> positions;
  for (std::size_t k = 0; k < fleet.size(); ++k) {
    SceneVehicle v;
    v.timeline = &fleet.timeline(k);
    v.now = v.timeline->at(t);
    v.propeller_angle = v.timeline->propeller_angle(t);
    v.offset = fleet.offset(k);
    v.paint = fleet.member(k).colour;
    v.label = fleet.member(k).label;
    positions.emplace_back(Eigen::Vector3d(v.now.x, v.now.y, v.now.z) + v.offset);
    input.fleet.push_back(std::move(v));
  }
  input.timeline = input.fleet.front().timeline;
  input.now = input.fleet.front().now;
  input.propeller_angle = input.fleet.front().propeller_angle;
  input.camera = camera_pose(camera, input.now, positions);
  input.animation_time_s = animation_time_s;
  const HudLayout layout = hud_.layout(fleet, t, settings_.width, settings_.height);
  compose(input, layout, [&](const std::vector<ScreenLabel>& labels) {
    hud_.draw(fleet, t, labels, layout, settings_.hud, settings_.width, settings_.height, dt);
  });
}

void FrameRenderer::compose(SceneInput& input, const HudLayout& layout,
                            const std::function<void(const std::vector<ScreenLabel>&)>& draw_hud) {
  target_.bind_for_drawing();
  input.width = settings_.width;
  input.height = settings_.height;
  input.panels = layout.opaque_panels();
  std::vector<PixelRect> covered;
  for (const auto& panel : input.panels) covered.push_back(panel.rect);
  input.open_areas = uncovered_area(settings_.width, settings_.height, covered);
  draw_hud(scene_.draw(input));
  target_.resolve();
}

void FrameRenderer::read_rgb(std::vector<std::uint8_t>& rgb) const {
  target_.read_rgb(rgb);
}

void FrameRenderer::read_rgbx(std::vector<std::uint8_t>& rgbx) const {
  target_.read_rgbx(rgbx);
}

}  // namespace divesim::render
