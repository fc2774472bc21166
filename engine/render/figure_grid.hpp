// A figure of several charts in a grid (small multiples: one panel per controller and manoeuvre, say),
// with a title over all of them and a caption, written as a PNG (atomically). The same chart code as
// the thesis' figures, so bands, axes, units and legends look the same everywhere. Needs a current GL
// context with the loader filled.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/chart.hpp"

namespace divesim::render {

struct FigureGrid {
  std::string title;    // over the whole figure
  std::string caption;  // small, bottom left: what the figure was made from
  int columns = 1;      // panels fill rows left to right
  std::vector<ChartSpec> panels;
  int width = 1800, height = 1000;  // [px]
};

// Writes the figure and returns each panel's data rectangle (in pixels, top-left origin) and axis
// ranges, in panel order, so callers and tests can find a value's pixel. Throws sim::OutputError when
// the file cannot be written, std::invalid_argument for an empty grid.
std::vector<ChartFrame> write_figure_grid(const FigureGrid& figure, const std::filesystem::path& file);

}  // namespace divesim::render
