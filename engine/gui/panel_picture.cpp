#include "gui/panel_picture.hpp"

#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cfloat>

#include "render/gl.hpp"

namespace divesim::gui {
namespace {

// The window's clear colour: what the panel's 94 % opaque background is blended over.
constexpr float kClear[3] = {0.09F, 0.10F, 0.13F};

// What a command can touch: its clip rectangle, narrowed to the box of the vertices it draws (a
// window's background is drawn under the whole display's clip rectangle).
ImVec4 drawn_area(const ImDrawList& list, const ImDrawCmd& c) {
  ImVec4 box(FLT_MAX, FLT_MAX, -FLT_MAX, -FLT_MAX);
  for (unsigned i = c.IdxOffset; i < c.IdxOffset + c.ElemCount; ++i) {
    const ImVec2 p = list.VtxBuffer[static_cast<int>(c.VtxOffset + list.IdxBuffer[static_cast<int>(i)])].pos;
    box = ImVec4(std::min(box.x, p.x), std::min(box.y, p.y), std::max(box.z, p.x), std::max(box.w, p.y));
  }
  return ImVec4(std::max(box.x, c.ClipRect.x), std::max(box.y, c.ClipRect.y), std::min(box.z, c.ClipRect.z),
                std::min(box.w, c.ClipRect.w));
}

// A list belongs to the panel when everything it draws lies in the panel. A window's anti-aliased
// border reaches a pixel out: the slack keeps that fringe (clipped by the picture) in.
bool drawn_inside(const ImDrawList& list, PixelRect r) {
  return std::all_of(list.CmdBuffer.begin(), list.CmdBuffer.end(), [&](const ImDrawCmd& c) {
    if (c.UserCallback != nullptr || c.ElemCount == 0) return true;
    const ImVec4 a = drawn_area(list, c);
    constexpr float slack = 1.5F;
    return a.x >= static_cast<float>(r.x) - slack && a.y >= static_cast<float>(r.y) - slack &&
           a.z <= static_cast<float>(r.x + r.width) + slack &&
           a.w <= static_cast<float>(r.y + r.height) + slack;
  });
}

}  // namespace

bool PanelPicture::render(const ImDrawData& frame, PixelRect panel, int window_height) {
  // ImGui's order is kept within each group; the other lists (text over the 3D view, a tooltip reaching
  // out of the panel) go over the picture, where a tooltip belongs anyway.
  std::vector<ImDrawList*> in_panel, elsewhere;
  for (int i = 0; i < frame.CmdListsCount; ++i) {
    ImDrawList* l = frame.CmdLists[i];
    (drawn_inside(*l, panel) ? in_panel : elsewhere).push_back(l);
  }

  GLint window_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &window_fbo);
  const int window_width = static_cast<int>(frame.DisplaySize.x * frame.FramebufferScale.x);
  const int y0 = window_height - panel.y - panel.height;  // GL rows count from the bottom
  const bool redraw = !picture_ || picture_->width() != window_width || picture_->height() != window_height ||
                      panel.x != drawn_rect_.x || panel.y != drawn_rect_.y ||
                      panel.width != drawn_rect_.width || panel.height != drawn_rect_.height ||
                      !drawn_.same_as(in_panel);
  if (redraw) {
    // Window-sized, drawn in window coordinates: the very transform and rasterisation of a direct draw.
    if (!picture_ || picture_->width() != window_width || picture_->height() != window_height)
      picture_ = std::make_unique<render::Framebuffer>(window_width, window_height, 0);
    picture_->bind_for_drawing();
    glEnable(GL_SCISSOR_TEST);
    glScissor(panel.x, y0, panel.width, panel.height);
    glClearColor(kClear[0], kClear[1], kClear[2], 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    ImDrawData data = render::draw_data_of(frame, in_panel);
    ImGui_ImplOpenGL3_RenderDrawData(&data);
    drawn_.take(in_panel);
    drawn_rect_ = panel;
  }
  picture_->resolve();  // bound for reading
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(window_fbo));
  glBlitFramebuffer(panel.x, y0, panel.x + panel.width, y0 + panel.height, panel.x, y0, panel.x + panel.width,
                    y0 + panel.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(window_fbo));

  if (!elsewhere.empty()) {
    ImDrawData data = render::draw_data_of(frame, elsewhere);
    ImGui_ImplOpenGL3_RenderDrawData(&data);
  }
  return redraw;
}

}  // namespace divesim::gui
