// What some ImGui draw lists draw, kept so that a later frame can tell whether its lists draw exactly the
// same: their vertices, indices, and per command the clip rectangle, texture, offsets and count, which
// together decide every pixel the OpenGL3 backend draws. The GUI's panel and the HUD's fixed layer are
// rasterised again only when that changes (PanelPicture, HudLayerCache).
#pragma once

#include <imgui.h>

#include <cstdint>
#include <vector>

namespace divesim::render {

class DrawListSnapshot {
 public:
  bool same_as(const std::vector<ImDrawList*>& lists) const;
  void take(const std::vector<ImDrawList*>& lists);

 private:
  std::vector<ImDrawVert> vertices_;
  std::vector<ImDrawIdx> indices_;
  std::vector<std::uint8_t> commands_;
};

// Some of a frame's lists (kept alive by the caller), to be drawn as the frame would draw them.
ImDrawData draw_data_of(const ImDrawData& frame, std::vector<ImDrawList*>& lists);

}  // namespace divesim::render
