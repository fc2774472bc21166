// The HUD's fixed layer (panel outlines, titles, labels, the gains, the charts' titles, grids, ticks and
// numbers), kept in a framebuffer of its own and copied into each frame's panels; it is rasterised again
// only when its draw list changes (a scrolling chart axis, another run). llvmpipe sets up each glyph's two
// triangles on the CPU, so drawing this layer into every frame costs far more than copying it, a
// row-by-row memcpy (bench_render FrameWithout720p/7 draws it every frame; engine/render/README.md "Speed").
// The frame's pixels are the same bytes as with every item drawn in one pass: no item of this layer covers a
// pixel that an item of the changing layer, drawn after it, covers too.
#pragma once

#include <imgui.h>

#include <memory>
#include <vector>

#include "render/draw_list_snapshot.hpp"
#include "render/framebuffer.hpp"
#include "render/scene_renderer.hpp"

namespace divesim::render {

class HudLayerCache {
 public:
  // Puts `layer` (one list of `frame`, after ImGui::Render) into the bound draw framebuffer's panels, which
  // the layer must not draw outside of: copied from the cache, drawn into the cache first when it differs
  // from the one cached, or drawn directly into a multisampled framebuffer (a copy cannot go there). Needs
  // the ImGui context whose OpenGL3 backend draws `frame`. True when it was rasterised.
  bool compose(const ImDrawData& frame, ImDrawList* layer, const std::vector<OpaquePanel>& panels);

 private:
  std::unique_ptr<Framebuffer> picture_;
  std::vector<OpaquePanel> drawn_panels_;
  DrawListSnapshot drawn_;
};

}  // namespace divesim::render
