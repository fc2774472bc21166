#include "render/comparison_figures.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/units.hpp"
#include "render/figure_grid.hpp"

namespace divesim::render {
namespace {

using ValueOf = double (*)(const telemetry::Sample&);

struct Quantity {
  const char* file;
  const char* title;
  const char* y_label;
  bool inverted;
  ValueOf value;
  ValueOf reference;  // null: none
};

const Quantity kQuantities[] = {
    {"compare_depth.png", "Depth", "depth z [m]", true, [](const telemetry::Sample& s) { return s.z; },
     [](const telemetry::Sample& s) { return s.depth_ref; }},
    {"compare_pitch.png", "Pitch angle", "pitch \xCE\xB8 [\xC2\xB0]", false,
     [](const telemetry::Sample& s) { return s.pitch * common::kDegPerRad; }, nullptr},
    {"compare_stern_plane.png", "Stern plane (applied)", "stern plane \xCE\xB4s [\xC2\xB0]", false,
     [](const telemetry::Sample& s) { return s.stern * common::kDegPerRad; }, nullptr},
    {"compare_heave_rate.png", "Heave rate", "heave rate w [m/s]", false,
     [](const telemetry::Sample& s) { return s.w; }, nullptr},
    {"compare_speed.png", "Surge speed", "surge speed u [m/s]", false,
     [](const telemetry::Sample& s) { return s.u; }, nullptr},
};

ChartSeries run_series(const telemetry::Telemetry& t, ValueOf value, ImU32 colour, bool dashed,
                       std::string label, float thickness) {
  ChartSeries s;
  s.colour = colour;
  s.dashed = dashed;
  s.label = std::move(label);
  s.thickness = thickness;
  for (const auto& sample : t.samples) {
    s.x.push_back(sample.t);
    s.y.push_back(value(sample));
  }
  return s;
}

}  // namespace

ImU32 comparison_colour(std::size_t k) {
  static const ImU32 kColours[] = {IM_COL32(0, 114, 178, 255), IM_COL32(213, 94, 0, 255),
                                   IM_COL32(0, 158, 115, 255), IM_COL32(204, 121, 167, 255),
                                   IM_COL32(230, 159, 0, 255), IM_COL32(86, 180, 233, 255)};
  return kColours[k % std::size(kColours)];
}

std::vector<ComparisonFigure> write_comparison_figures(const std::vector<ComparedRun>& runs,
                                                       const std::filesystem::path& dir) {
  if (runs.empty()) throw std::invalid_argument("no runs to compare");
  double t0 = 0.0, t1 = 0.0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& samples = runs[k].telemetry->samples;
    if (samples.empty()) continue;
    t0 = k == 0 ? samples.front().t : std::min(t0, samples.front().t);
    t1 = k == 0 ? samples.back().t : std::max(t1, samples.back().t);
  }
  const telemetry::Telemetry& lead = *runs.front().telemetry;
  std::vector<ComparisonFigure> figures;
  for (const Quantity& q : kQuantities) {
    ChartSpec spec;
    spec.x.label = "time t [s]";
    spec.x.ticks = 10;
    spec.x.min = t0;
    spec.x.max = std::max(t1, t0 + 1e-3);
    spec.y.label = q.y_label;
    spec.y.inverted = q.inverted;
    ComparisonFigure figure;
    figure.file = dir / q.file;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      figure.run_colours.push_back(comparison_colour(k));
      spec.series.push_back(
          run_series(*runs[k].telemetry, q.value, comparison_colour(k), false, runs[k].label, 2.6F));
    }
    if (q.reference != nullptr) {
      ChartSeries reference =
          run_series(lead, q.reference, IM_COL32(20, 20, 20, 255), true, "reference", 2.0F);
      if (has_data(reference)) spec.series.push_back(std::move(reference));
    }
    FigureGrid grid;
    grid.title = lead.scenario + ": " + q.title + ", " + std::to_string(runs.size()) + " controllers";
    grid.caption =
        "divesim compare " + lead.scenario + " (same scenario, seed and conditions for every controller)";
    grid.width = 1600;
    grid.height = 900;
    grid.panels = {spec};
    figure.panel = write_figure_grid(grid, figure.file).front();
    figures.push_back(std::move(figure));
  }
  return figures;
}

}  // namespace divesim::render
