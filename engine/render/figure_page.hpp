// A white page drawn with ImGui draw lists into an offscreen 4x MSAA framebuffer and written as a PNG:
// the frame every figure (the run's figure set, figure grids, the rule map) is drawn in. One page can
// write many figures of its size, reusing its framebuffer and fonts. Needs a current GL context with the
// loader filled.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "render/chart.hpp"
#include "render/framebuffer.hpp"
#include "render/imgui_layer.hpp"

namespace divesim::render {

class FigurePage {
 public:
  FigurePage(int width, int height, float font_px);

  // Clears the page to white, lets draw fill it, and writes it to file (write_png: atomically). Throws
  // sim::OutputError when the file cannot be written.
  void write(const std::filesystem::path& file, const std::function<void(ImDrawList*, const Fonts&)>& draw);

  // The charts' style on this page: its fonts (the title in title_font), black on white, with the given
  // padding and tick length [px].
  static ChartStyle chart_style(const Fonts& fonts, ImFont* title_font, float padding, float tick_length);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  Framebuffer framebuffer_;
  ImGuiLayer imgui_;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace divesim::render
