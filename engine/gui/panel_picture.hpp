// The side panel as a picture that is rasterised again only when ImGui draws something different.
// ImGui is immediate mode: every frame lays out the whole panel, which is cheap on the CPU (a couple of
// thousand vertices), but filling 380x720 blended pixels on llvmpipe costs more than the layout. Most
// frames draw the panel exactly as the frame before (the time shown changes at 10 Hz, the rest when
// the user acts), so the draw lists are compared with the last frame's and, when equal, the last
// picture is copied into the window instead.
#pragma once

#include <imgui.h>

#include <memory>
#include <vector>

#include "render/draw_list_snapshot.hpp"
#include "render/framebuffer.hpp"
#include "render/pixel_rect.hpp"

namespace divesim::gui {

using render::PixelRect;  // window pixels

class PanelPicture {
 public:
  // Draws a frame's ImGui output into the bound window framebuffer (window_height tall) through the
  // current context's OpenGL3 backend: the lists clipped to `panel` via the picture, the others
  // (text over the 3D view, tooltips reaching out of the panel) directly on top of it.
  // True when the picture was rasterised again.
  bool render(const ImDrawData& frame, PixelRect panel, int window_height);

 private:
  std::unique_ptr<render::Framebuffer> picture_;
  PixelRect drawn_rect_;
  render::DrawListSnapshot drawn_;  // the last picture's draw lists
};

}  // namespace divesim::gui
