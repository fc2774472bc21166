#include "render/figure_page.hpp"

#include <imgui.h>

#include "render/gl.hpp"
#include "render/image_file.hpp"

namespace divesim::render {

FigurePage::FigurePage(int width, int height, float font_px)
    : width_(width), height_(height), framebuffer_(width, height, 4), imgui_(font_px) {}

ChartStyle FigurePage::chart_style(const Fonts& fonts, ImFont* title_font, float padding, float tick_length) {
  ChartStyle style;
  style.title_font = title_font;
  style.label_font = fonts.regular;
  style.tick_font = fonts.small;
  style.padding = padding;
  style.tick_length = tick_length;
  return style;
}

void FigurePage::write(const std::filesystem::path& file,
                       const std::function<void(ImDrawList*, const Fonts&)>& draw) {
  framebuffer_.bind_for_drawing();
  glClearColor(1.0F, 1.0F, 1.0F, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  imgui_.begin_frame(width_, height_, 1.0F / 30.0F);
  draw(imgui_.background(), imgui_.fonts());
  imgui_.render();
  framebuffer_.resolve();
  framebuffer_.read_rgb(rgb_);
  write_png(file, width_, height_, rgb_);
}

}  // namespace divesim::render
