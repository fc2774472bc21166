#include "render/figure_grid.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/figure_page.hpp"

namespace divesim::render {

std::vector<ChartFrame> write_figure_grid(const FigureGrid& figure, const std::filesystem::path& file) {
  if (figure.panels.empty() || figure.columns < 1) throw std::invalid_argument("a figure grid needs panels");
  // Text scaled with the height, but never below what reads at 100 % zoom.
  FigurePage page(figure.width, figure.height,
                  std::max(17.0F, std::round(static_cast<float>(figure.height) / 1000.0F * 22.0F)));
  std::vector<ChartFrame> frames;
  page.write(file, [&](ImDrawList* list, const Fonts& f) {
    const ChartStyle style = FigurePage::chart_style(f, f.bold, 14.0F, 7.0F);

    const auto w = static_cast<float>(figure.width);
    const auto h = static_cast<float>(figure.height);
    const float title_h = figure.title.empty() ? 0.0F : f.large->FontSize + 20.0F;
    if (!figure.title.empty()) {
      const ImVec2 size = f.large->CalcTextSizeA(f.large->FontSize, 1e9F, 0.0F, figure.title.c_str());
      list->AddText(f.large, f.large->FontSize, ImVec2(0.5F * (w - size.x), 10.0F), IM_COL32(20, 20, 20, 255),
                    figure.title.c_str());
    }
    const float caption_h = figure.caption.empty() ? 0.0F : f.small->FontSize + 12.0F;
    if (!figure.caption.empty()) {
      list->AddText(f.small, f.small->FontSize, ImVec2(14.0F, h - caption_h + 2.0F),
                    IM_COL32(110, 110, 110, 255), figure.caption.c_str());
    }
    const auto columns = static_cast<std::size_t>(figure.columns);
    const std::size_t rows = (figure.panels.size() + columns - 1) / columns;
    const float cell_w = w / static_cast<float>(columns);
    const float cell_h = (h - title_h - caption_h) / static_cast<float>(rows);
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
      const float x0 = static_cast<float>(i % columns) * cell_w;
      const float y0 = title_h + static_cast<float>(i / columns) * cell_h;
      frames.push_back(
          draw_chart(list, ImVec2(x0, y0), ImVec2(x0 + cell_w, y0 + cell_h), figure.panels[i], style));
    }
  });
  return frames;
}

}  // namespace divesim::render
