#include "gui/strip_charts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "common/units.hpp"
#include "render/chart.hpp"

namespace divesim::gui {
namespace {

constexpr std::array<ImU32, 6> kSignalColours{IM_COL32(255, 170, 60, 255),  IM_COL32(120, 220, 120, 255),
                                              IM_COL32(230, 110, 200, 255), IM_COL32(110, 200, 255, 255),
                                              IM_COL32(240, 230, 90, 255),  IM_COL32(255, 110, 110, 255)};

render::ChartStyle dark_style(const render::Fonts& fonts) {
  render::ChartStyle s;
  s.title_font = fonts.bold;
  s.label_font = fonts.small;
  s.tick_font = fonts.small;
  s.background = IM_COL32(22, 26, 32, 255);
  s.plot_background = IM_COL32(14, 17, 22, 255);
  s.frame = IM_COL32(120, 130, 145, 255);
  s.grid = IM_COL32(60, 68, 80, 255);
  s.text = IM_COL32(220, 226, 235, 255);
  s.legend_background = IM_COL32(22, 26, 32, 220);
  s.padding = 6.0F;
  s.tick_length = 4.0F;
  return s;
}

// The samples within [t_lo, now] as x/y series of one quantity.
template <typename Get>
render::ChartSeries series_of(const std::vector<telemetry::Sample>& samples, std::size_t first, Get get,
                              ImU32 colour, bool dashed, std::string label) {
  render::ChartSeries s;
  s.colour = colour;
  s.dashed = dashed;
  s.thickness = dashed ? 1.5F : 2.0F;
  s.label = std::move(label);
  for (std::size_t i = first; i < samples.size(); ++i) {
    const double y = get(samples[i]);
    if (!std::isfinite(y)) continue;
    s.x.push_back(samples[i].t);
    s.y.push_back(y);
  }
  return s;
}

}  // namespace

void draw_strip_charts(ImDrawList* list, ImVec2 min, ImVec2 max, const telemetry::Telemetry& telemetry,
                       const StripChartOptions& options, const render::Fonts& fonts) {
  const auto& samples = telemetry.samples;
  if (samples.empty()) return;
  const double t_now = samples.back().t;
  const double t_lo = std::max(samples.front().t, t_now - options.window_s);
  const double t_hi = std::max(t_lo + options.window_s, t_now);
  const auto first = static_cast<std::size_t>(
      std::lower_bound(samples.begin(), samples.end(), t_lo,
                       [](const telemetry::Sample& s, double t) { return s.t < t; }) -
      samples.begin());

  auto spec = [&](const char* title, const char* y_label, bool inverted,
                  std::vector<render::ChartSeries> series) {
    render::ChartSpec c;
    c.title = title;
    c.x = {"t [s]", t_lo, t_hi, false, 6};
    c.y = {y_label, std::nullopt, std::nullopt, inverted, 4};
    std::erase_if(series, [](const render::ChartSeries& s) { return s.x.empty(); });
    c.series = std::move(series);
    return c;
  };
  const ImU32 blue = IM_COL32(90, 170, 255, 255), white = IM_COL32(235, 235, 235, 255);
  const ImU32 green = IM_COL32(110, 220, 140, 255), orange = IM_COL32(255, 170, 70, 255);
  std::vector<render::ChartSpec> charts;
  charts.push_back(
      spec("Depth", "z [m]", true,
           {series_of(
                samples, first, [](const telemetry::Sample& s) { return s.z; }, blue, false, "depth"),
            series_of(
                samples, first, [](const telemetry::Sample& s) { return s.depth_ref; }, white, true,
                "reference")}));
  charts.push_back(
      spec("Pitch", "\xCE\xB8 [\xC2\xB0]", false,
           {series_of(
                samples, first, [](const telemetry::Sample& s) { return s.pitch * common::kDegPerRad; },
                green, false, "pitch"),
            series_of(
                samples, first, [](const telemetry::Sample& s) { return s.pitch_cmd * common::kDegPerRad; },
                white, true, "command")}));
  charts.push_back(
      spec("Stern plane", "\xCE\xB4s [\xC2\xB0]", false,
           {series_of(
                samples, first, [](const telemetry::Sample& s) { return s.stern * common::kDegPerRad; },
                orange, false, "applied"),
            series_of(
                samples, first, [](const telemetry::Sample& s) { return s.stern_cmd * common::kDegPerRad; },
                white, true, "command")}));
  std::vector<render::ChartSeries> signal_series;
  for (std::size_t k = 0; k < options.signals.size(); ++k) {
    const std::size_t index = options.signals[k];
    if (index >= telemetry.signal_names.size()) continue;
    signal_series.push_back(series_of(
        samples, first,
        [index](const telemetry::Sample& s) {
          return index < s.signals.size() ? s.signals[index] : std::numeric_limits<double>::quiet_NaN();
        },
        kSignalColours[k % kSignalColours.size()], false, telemetry.signal_names[index]));
  }
  charts.push_back(
      spec(options.signals.empty() ? "Controller signals (pick them in the panel)" : "Controller signals",
           "value", false, std::move(signal_series)));

  const render::ChartStyle style = dark_style(fonts);
  const float gap = 4.0F;
  const float w = 0.5F * (max.x - min.x - gap), h = 0.5F * (max.y - min.y - gap);
  for (std::size_t i = 0; i < charts.size(); ++i) {
    const float x0 = min.x + static_cast<float>(i % 2) * (w + gap);
    const float y0 = min.y + static_cast<float>(i / 2) * (h + gap);
    render::draw_chart(list, ImVec2(x0, y0), ImVec2(x0 + w, y0 + h), charts[i], style);
  }
}

}  // namespace divesim::gui
