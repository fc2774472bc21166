// Line charts (with optional filled bands) drawn onto an ImGui draw list: axes with nice ticks and numbers,
// grid, units, legend, title, solid or dashed series, optional inverted y (depth grows downward). The HUD's
// strip charts and the PNG figures are the same code at different sizes.
#pragma once

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace divesim::render {

// The smallest interval holding every finite value added; empty (not valid) until one is.
struct ValueRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

struct ChartSeries {
  std::vector<double> x, y;
  ImU32 colour = IM_COL32(40, 90, 200, 255);
  float thickness = 2.0F;
  bool dashed = false;
  std::string label;
};

// Whether the series has a finite value to draw.
inline bool has_data(const ChartSeries& series) {
  return std::any_of(series.y.begin(), series.y.end(), [](double v) { return std::isfinite(v); });
}

// A filled band between two curves over the same x (an envelope: min-max, 5-95 %), drawn under the
// series in an opaque colour so overlapping bands stay legible in print. NaN ends a stretch.
struct ChartBand {
  std::vector<double> x, lo, hi;
  ImU32 colour = IM_COL32(200, 215, 240, 255);
  std::string label;
};

struct ChartAxis {
  std::string label;               // with unit, e.g. "depth z [m]"
  std::optional<double> min, max;  // fixed limits; unset: from the data, widened to whole ticks
  bool inverted = false;           // larger values downward (depth)
  int ticks = 6;                   // about this many intervals
  // The values are log10 of the quantity (frequency on a Bode plot): ticks at whole decades labelled
  // with the quantity (0.01, 0.1, 1, 10), thin grid lines at 2..9 of each decade.
  bool decades = false;
};

struct ChartSpec {
  std::string title;
  ChartAxis x, y;
  std::vector<ChartBand> bands;  // drawn first, in order
  std::vector<ChartSeries> series;
  bool legend = true;
};

struct ChartStyle {
  ImFont* title_font = nullptr;
  ImFont* label_font = nullptr;
  ImFont* tick_font = nullptr;
  ImU32 background = IM_COL32(255, 255, 255, 255);
  ImU32 plot_background = IM_COL32(255, 255, 255, 255);
  ImU32 frame = IM_COL32(30, 30, 30, 255);
  ImU32 grid = IM_COL32(220, 222, 228, 255);
  ImU32 text = IM_COL32(20, 20, 20, 255);
  ImU32 legend_background = IM_COL32(255, 255, 255, 230);
  float padding = 12.0F;     // around everything [px]
  float tick_length = 6.0F;  // [px]
  float rounding = 0.0F;     // background corner radius [px]
};

// The rectangle the data occupies, for callers that annotate it (markers, current-value dots).
struct ChartFrame {
  ImVec2 plot_min, plot_max;
  double x_lo, x_hi, y_lo, y_hi;
  bool y_inverted;
  ImVec2 to_screen(double x, double y) const;
};

ChartFrame draw_chart(ImDrawList* list, ImVec2 min, ImVec2 max, const ChartSpec& spec,
                      const ChartStyle& style);

// The same onto two lists: `axes` gets what depends on the axes only (title, grid, ticks and their
// numbers, axis labels), `data` the rest, drawn after it (bands, series, the plot's frame over them, the
// legend). The HUD keeps its axes from frame to frame (HudLayerCache). `x_axis`, when set, gets the x
// axis's grid lines, ticks and numbers instead of `axes`: the HUD's time axis scrolls with every frame
// once a run is longer than its window, and the rest of the axes stay put.
struct ChartLists {
  ImDrawList* axes;
  ImDrawList* data;
  ImDrawList* x_axis = nullptr;
};
ChartFrame draw_chart(const ChartLists& lists, ImVec2 min, ImVec2 max, const ChartSpec& spec,
                      const ChartStyle& style);

// Text turned 90 degrees counter-clockwise (for y-axis labels), centred on `centre`.
void add_vertical_text(ImDrawList* list, ImFont* font, ImVec2 centre, ImU32 colour, const std::string& text);

}  // namespace divesim::render
