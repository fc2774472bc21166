#include "render/hud_layer_cache.hpp"

#include <imgui_impl_opengl3.h>

#include <algorithm>

#include "render/gl.hpp"

namespace divesim::render {
namespace {

bool same_panels(const std::vector<OpaquePanel>& a, const std::vector<OpaquePanel>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const OpaquePanel& p, const OpaquePanel& q) {
    return p.rect.x == q.rect.x && p.rect.y == q.rect.y && p.rect.width == q.rect.width &&
           p.rect.height == q.rect.height && p.colour == q.colour;
  });
}

}  // namespace

bool HudLayerCache::compose(const ImDrawData& frame, ImDrawList* layer,
                            const std::vector<OpaquePanel>& panels) {
  if (panels.empty()) return false;  // nowhere for the layer to go (no HUD)
  std::vector<ImDrawList*> lists{layer};
  ImDrawData data = draw_data_of(frame, lists);
  GLint sample_buffers = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sample_buffers);
  if (sample_buffers > 0) {
    ImGui_ImplOpenGL3_RenderDrawData(&data);
    return true;
  }
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  const int width = static_cast<int>(frame.DisplaySize.x * frame.FramebufferScale.x);
  const int height = static_cast<int>(frame.DisplaySize.y * frame.FramebufferScale.y);
  const bool resized = !picture_ || picture_->width() != width || picture_->height() != height;
  const bool redraw = resized || !same_panels(panels, drawn_panels_) || !drawn_.same_as(lists);
  if (redraw) {
    // Frame-sized and drawn in frame coordinates: the very transform and rasterisation of a direct draw.
    if (resized) picture_ = std::make_unique<Framebuffer>(width, height, 0);
    picture_->bind_for_drawing();
    fill_panels(panels, height);
    ImGui_ImplOpenGL3_RenderDrawData(&data);
    drawn_.take(lists);
    drawn_panels_ = panels;
  }
  picture_->resolve();  // bound for reading
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
  for (const OpaquePanel& panel : panels) {
    const PixelRect& r = panel.rect;
    const int y0 = height - r.y - r.height;  // GL's rows count from the bottom
    glBlitFramebuffer(r.x, y0, r.x + r.width, y0 + r.height, r.x, y0, r.x + r.width, y0 + r.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
  return redraw;
}

}  // namespace divesim::render
