// One frame of the dive: scene, then HUD, into an offscreen framebuffer that can be read back (video,
// PNG, tests) or shown in a window. The single code path for OSMesa and GLFW.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "render/camera.hpp"
#include "render/fleet.hpp"
#include "render/framebuffer.hpp"
#include "render/hud.hpp"
#include "render/scene_renderer.hpp"
#include "render/timeline.hpp"

namespace divesim::render {

struct FrameSettings {
  int width = 1280, height = 720;
  int msaa = 0;  // samples; 0 or 1: none
  SceneOptions scene;
  HudOptions hud;
};

class FrameRenderer {
 public:
  // Needs a current GL context with the loader filled (load_gl).
  explicit FrameRenderer(const FrameSettings& settings);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Renders the state at time t seen by the given camera. dt: video seconds per frame (animation and
  // ImGui clock). animation_time_s drives the caustics and ripples (video time, so they look the same at
  // any playback speed).
  void render(const Timeline& timeline, double t, const CameraSettings& camera, double animation_time_s,
              float dt);
  // The same for several runs in the same water (a comparison): every vehicle at time t, drawn at its
  // offset in its paint and framed together by the camera; the HUD's comparison panel and charts.
  void render(const Fleet& fleet, double t, const CameraSettings& camera, double animation_time_s, float dt);
  // The frame rendered last, as RGB or as RGBX (Framebuffer::read_rgbx).
  void read_rgb(std::vector<std::uint8_t>& rgb) const;
  void read_rgbx(std::vector<std::uint8_t>& rgbx) const;
  const Framebuffer& framebuffer() const { return target_; }
  const FrameSettings& settings() const { return settings_; }

 private:
  friend struct testing::RenderHooks;  // reaches the scene's and the HUD's variants

  // Scene (input: the state and camera set), then the HUD by draw_hud over the panels of `layout`.
  void compose(SceneInput& input, const HudLayout& layout,
               const std::function<void(const std::vector<ScreenLabel>&)>& draw_hud);

  FrameSettings settings_;
  Framebuffer target_;
  SceneRenderer scene_;
  Hud hud_;
};

}  // namespace divesim::render
