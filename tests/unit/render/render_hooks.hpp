// What tests and benchmarks change in the renderer and nothing else does: parts of the frame left out
// (to look at or time the rest) and the reference ways of drawing that the shipped ones are compared
// with (open water over the whole screen, the far seabed textured, the HUD's fixed layer drawn into every
// frame), plus what the renderer did that the pixels cannot show. The classes befriend RenderHooks; the
// shipped code never calls it.
#pragma once

#include <cstddef>

#include "render/frame_renderer.hpp"
#include "render/hud.hpp"
#include "render/scene_renderer.hpp"
#include "render/video_writer.hpp"

namespace divesim::render::testing {

struct RenderHooks {
  // The scene's parts and ways of drawing (SceneRenderer::Variant: vehicle, trail, reference, ruler,
  // open_water_band, flat_far_part), all true by default.
  static auto& variant(SceneRenderer& scene) { return scene.variant_; }
  static auto& scene_variant(FrameRenderer& renderer) { return renderer.scene_.variant_; }
  // The HUD's (Hud::Variant: panels, charts, cache_fixed_layer), all true by default.
  static auto& hud_variant(FrameRenderer& renderer) { return renderer.hud_.variant_; }

  // Whether the scene's last frame drew open water on the band only (open_water_band.hpp).
  static bool drew_open_water_band(const SceneRenderer& scene) { return scene.drew_open_water_band_; }
  // How many times the HUD's fixed layer was rasterised into its cache (HudLayerCache).
  static std::size_t fixed_layer_draws(const FrameRenderer& renderer) {
    return renderer.hud_.fixed_layer_draws_;
  }

  static int encoder_pid(const VideoWriter& video) { return video.pid_; }
};

// The scene without the vehicle, the trail, the reference marks and the ruler: water, seabed and surface.
inline void leave_out_marks_and_vehicle(SceneRenderer& scene) {
  auto& v = RenderHooks::variant(scene);
  v.vehicle = v.trail = v.reference = v.ruler = false;
}

// Frames of the scene and its ruler labels only: no HUD panels or charts.
inline void leave_out_hud(FrameRenderer& renderer) {
  auto& v = RenderHooks::hud_variant(renderer);
  v.panels = v.charts = false;
}

}  // namespace divesim::render::testing
