// One Dear ImGui context with its OpenGL3 backend and fonts, used without any platform backend: the
// caller supplies the display size and a fixed time step, so the output depends on nothing else
// (no clock, no imgui.ini). The HUD and the figures each own one, at their own font sizes.
#pragma once

#include <vector>

struct ImGuiContext;
struct ImFont;
struct ImDrawList;
struct ImDrawData;

namespace divesim::render {

struct Fonts {
  ImFont* small = nullptr;    // tick labels, legends
  ImFont* regular = nullptr;  // text
  ImFont* bold = nullptr;     // values, titles
  ImFont* large = nullptr;    // headings
};

class ImGuiLayer {
 public:
  // base_px: the regular font's pixel height; the others scale from it. Uses DejaVu Sans from Debian's
  // fonts-dejavu-core when present (crisp at any size through stb_truetype), else ImGui's built-in font.
  explicit ImGuiLayer(float base_px);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Starts a frame of width x height pixels; dt only advances ImGui's own clock (must be > 0).
  void begin_frame(int width, int height, float dt);
  // Draw lists valid between begin_frame and render.
  ImDrawList* background() const;
  ImDrawList* foreground() const;
  // Renders the frame into the bound framebuffer.
  void render();
  // Or ends it without drawing, for callers that draw its lists apart (the HUD's fixed layer), then draws
  // some of them into the bound framebuffer.
  const ImDrawData& end_frame();
  void draw(std::vector<ImDrawList*> lists);

  const Fonts& fonts() const { return fonts_; }

 private:
  ImGuiContext* context_ = nullptr;
  Fonts fonts_;
};

}  // namespace divesim::render
