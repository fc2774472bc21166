#include "gui/strip_chart_view.hpp"

#include <imgui.h>

#include "render/gl.hpp"

namespace divesim::gui {
namespace {

// What the charts' ImGui window showed between the charts: the dark style's window background
// (0.06 grey at 94 % alpha) over the window's clear colour (0.09, 0.10, 0.13).
constexpr float kGapColour[3] = {0.0618F, 0.0624F, 0.0642F};
constexpr float kInset = 4.0F;  // [px] around the grid of charts

}  // namespace

StripChartView::StripChartView() {
  ImGuiContext* current = ImGui::GetCurrentContext();
  layer_ = std::make_unique<render::ImGuiLayer>(15.0F);
  ImGui::SetCurrentContext(current);  // ImGuiLayer leaves its own current when there was none
}

bool StripChartView::update(const telemetry::Telemetry& telemetry, std::size_t run,
                            const StripChartOptions& options, int width, int height, double wall_s,
                            bool latest) {
  Content now{run, telemetry.samples.size(), options.window_s, options.signals, width, height};
  if (picture_ && now == drawn_) return false;
  Content only_new_samples = now;
  only_new_samples.samples = drawn_.samples;
  if (!latest && picture_ && only_new_samples == drawn_ && now.samples > drawn_.samples &&
      wall_s - drawn_at_s_ < 1.0 / kMaxSampleRedraws_hz)
    return false;
  if (!picture_ || picture_->width() != width || picture_->height() != height)
    picture_ = std::make_unique<render::Framebuffer>(width, height, 0);

  ImGuiContext* current = ImGui::GetCurrentContext();
  picture_->bind_for_drawing();
  glClearColor(kGapColour[0], kGapColour[1], kGapColour[2], 1.0F);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  layer_->begin_frame(width, height, 1.0F / 30.0F);
  const auto w = static_cast<float>(width), h = static_cast<float>(height);
  // The 1 px frame ImGui draws around a window, as the panel has.
  layer_->background()->AddRect(ImVec2(0.0F, 0.0F), ImVec2(w, h), ImGui::GetColorU32(ImGuiCol_Border));
  draw_strip_charts(layer_->background(), ImVec2(kInset, kInset), ImVec2(w - kInset, h - kInset), telemetry,
                    options, layer_->fonts());
  layer_->render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ImGui::SetCurrentContext(current);
  drawn_ = std::move(now);
  drawn_at_s_ = wall_s;
  return true;
}

void StripChartView::blit_to(unsigned target, int x, int y) const {
  if (!picture_) return;
  const int w = picture_->width(), h = picture_->height();
  picture_->resolve();  // binds the picture for reading
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, w, h, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

}  // namespace divesim::gui
