#include "render/plots.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "common/atomic_file.hpp"
#include "common/units.hpp"
#include "render/chart.hpp"
#include "render/figure_page.hpp"
#include "render/rule_map.hpp"

namespace divesim::render {
namespace {

// Colour-blind-safe pairs (Okabe-Ito): measured quantities solid, references and commands dashed.
const ImU32 kBlue = IM_COL32(0, 114, 178, 255);
const ImU32 kOrange = IM_COL32(230, 159, 0, 255);
const ImU32 kVermillion = IM_COL32(213, 94, 0, 255);
const ImU32 kGreen = IM_COL32(0, 158, 115, 255);
const ImU32 kPurple = IM_COL32(204, 121, 167, 255);
const ImU32 kSky = IM_COL32(86, 180, 233, 255);
const ImU32 kSeries[] = {kBlue, kVermillion, kGreen, kPurple, kOrange, kSky};

using Getter = std::function<double(const telemetry::Sample&)>;

ChartSeries series_of(const telemetry::Telemetry& t, const Getter& x, const Getter& y, ImU32 colour,
                      bool dashed, std::string label, float thickness) {
  ChartSeries s;
  s.colour = colour;
  s.dashed = dashed;
  s.label = std::move(label);
  s.thickness = thickness;
  s.x.reserve(t.samples.size());
  s.y.reserve(t.samples.size());
  for (const auto& sample : t.samples) {
    s.x.push_back(x(sample));
    s.y.push_back(y(sample));
  }
  return s;
}

bool nonzero(const ChartSeries& s) {
  return std::any_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v) && std::abs(v) > 1e-9; });
}

// Strips a trailing "[unit]" from a signal name ("vartheta1[-]" -> "vartheta1", "[-]").
std::pair<std::string, std::string> split_unit(const std::string& name) {
  const auto open = name.rfind('[');
  if (open == std::string::npos || name.back() != ']') return {name, ""};
  return {name.substr(0, open), name.substr(open)};
}

// A caption naming the run, so a figure taken out of its folder still says what it shows.
std::string caption_of(const telemetry::Telemetry& t) {
  return t.scenario + "  \xC2\xB7  " + (t.controller.empty() ? "open_loop" : t.controller) +
         (t.complete ? "" : "  \xC2\xB7  stopped early: " + t.stop_reason);
}

class FigureWriter {
 public:
  FigureWriter(const telemetry::Telemetry& telemetry, const std::filesystem::path& dir,
               const PlotOptions& options)
      : telemetry_(telemetry),
        dir_(dir),
        page_(options.width, options.height,
              std::round(static_cast<float>(options.height) / 900.0F * 24.0F)) {}

  // One figure with the given charts stacked vertically.
  void write(const std::string& file, const std::vector<ChartSpec>& charts) {
    const auto path = dir_ / file;
    page_.write(path, [&](ImDrawList* list, const Fonts& f) {
      const ChartStyle style = FigurePage::chart_style(f, f.large, 18.0F, 8.0F);
      const auto w = static_cast<float>(page_.width());
      const auto h = static_cast<float>(page_.height());
      const std::string caption = caption_of(telemetry_);
      const float caption_h = f.small->FontSize + 12.0F;
      list->AddText(f.small, f.small->FontSize, ImVec2(18.0F, h - caption_h + 2.0F),
                    IM_COL32(110, 110, 110, 255), caption.c_str());
      const float chart_h = (h - caption_h) / static_cast<float>(charts.size());
      for (std::size_t i = 0; i < charts.size(); ++i) {
        const float y0 = static_cast<float>(i) * chart_h;
        draw_chart(list, ImVec2(0.0F, y0), ImVec2(w, y0 + chart_h), charts[i], style);
      }
    });
    written_.push_back(path);
  }

  // The rule table of a fuzzy depth loop, shaded by use (rule_map.hpp), on the same page.
  void write_rules(const RuleActivity& rules) {
    const auto path = dir_ / "rules.png";
    write_rule_map(rules, "Fuzzy rule activity (" + telemetry_.controller + ")", caption_of(telemetry_), path,
                   page_);
    written_.push_back(path);
  }

  std::vector<std::filesystem::path> written() const { return written_; }

 private:
  const telemetry::Telemetry& telemetry_;
  std::filesystem::path dir_;
  FigurePage page_;
  std::vector<std::filesystem::path> written_;
};

ChartSpec time_chart(double t0, double t1, std::string title, std::string y_label, bool inverted,
                     std::vector<ChartSeries> series) {
  ChartSpec spec;
  spec.title = std::move(title);
  spec.x.label = "time t [s]";
  spec.x.ticks = 10;
  spec.x.min = t0;  // time axes span exactly the run
  spec.x.max = t1;
  spec.y.label = std::move(y_label);
  spec.y.inverted = inverted;
  std::erase_if(series, [](const ChartSeries& s) { return !has_data(s); });
  spec.series = std::move(series);
  return spec;
}

}  // namespace

std::vector<SignalPage> controller_signal_pages(const telemetry::Telemetry& t, int per_page) {
  const auto per = static_cast<std::size_t>(std::max(per_page, 1));
  std::vector<std::size_t> shown;
  for (const std::string& name : t.explaining_signals) {
    const auto it = std::find(t.signal_names.begin(), t.signal_names.end(), name);
    if (it != t.signal_names.end()) shown.push_back(static_cast<std::size_t>(it - t.signal_names.begin()));
  }
  if (shown.empty()) {
    const auto rules = rule_activity(t);
    for (std::size_t k = 0; k < t.signal_names.size(); ++k) {
      const bool firing =
          rules && std::find(rules->signals.begin(), rules->signals.end(), k) != rules->signals.end();
      const std::string bare = split_unit(t.signal_names[k]).first;
      const bool flag = std::find(t.flags.begin(), t.flags.end(), bare) != t.flags.end();
      if (!firing && !flag) shown.push_back(k);
    }
  }
  shown.resize(std::min(shown.size(), 2 * per));
  std::vector<SignalPage> pages;
  for (std::size_t first = 0; first < shown.size(); first += per) {
    SignalPage page;
    page.file = pages.empty() ? "signals.png" : "signals_2.png";
    page.title = "Controller signals (" + t.controller + ")" + (pages.empty() ? "" : ", continued");
    page.signals.assign(shown.begin() + static_cast<std::ptrdiff_t>(first),
                        shown.begin() + static_cast<std::ptrdiff_t>(std::min(shown.size(), first + per)));
    pages.push_back(std::move(page));
  }
  return pages;
}

std::vector<std::filesystem::path> write_plots(const telemetry::Telemetry& t,
                                               const std::filesystem::path& dir, const PlotOptions& options) {
  common::ensure_writable_directory(dir);
  FigureWriter figures(t, dir, options);
  const float thick = 2.6F * static_cast<float>(options.height) / 900.0F;
  const float thin = 2.2F * static_cast<float>(options.height) / 900.0F;
  const Getter time = [](const telemetry::Sample& s) { return s.t; };
  const double t0 = t.samples.empty() ? 0.0 : t.samples.front().t;
  const double t1 = t.samples.empty() ? 1.0 : std::max(t.samples.back().t, t0 + 1e-3);

  figures.write("depth.png", {time_chart(t0, t1, "Depth and reference", "depth z [m]", true,
                                         {series_of(
                                              t, time, [](const telemetry::Sample& s) { return s.z; }, kBlue,
                                              false, "depth z", thick),
                                          series_of(
                                              t, time, [](const telemetry::Sample& s) { return s.depth_ref; },
                                              kVermillion, true, "reference z_d", thin)})});
  figures.write(
      "pitch.png",
      {time_chart(t0, t1, "Pitch angle and command", "pitch \xCE\xB8 [\xC2\xB0]", false,
                  {series_of(
                       t, time, [](const telemetry::Sample& s) { return s.pitch * common::kDegPerRad; },
                       kBlue, false, "pitch \xCE\xB8", thick),
                   series_of(
                       t, time, [](const telemetry::Sample& s) { return s.pitch_cmd * common::kDegPerRad; },
                       kVermillion, true, "command \xCE\xB8_d", thin)})});
  figures.write(
      "heave_rate.png",
      {time_chart(t0, t1, "Heave rate along the path", "heave rate w [m/s]", false,
                  {series_of(
                      t, time, [](const telemetry::Sample& s) { return s.w; }, kGreen, false, "w", thick)})});
  figures.write(
      "stern_plane.png",
      {time_chart(t0, t1, "Stern plane", "stern plane \xCE\xB4s [\xC2\xB0]", false,
                  {series_of(
                       t, time, [](const telemetry::Sample& s) { return s.stern * common::kDegPerRad; },
                       kBlue, false, "applied \xCE\xB4s", thick),
                   series_of(
                       t, time, [](const telemetry::Sample& s) { return s.stern_cmd * common::kDegPerRad; },
                       kVermillion, true, "commanded", thin)})});
  auto rudder = series_of(
      t, time, [](const telemetry::Sample& s) { return s.rudder * common::kDegPerRad; }, kBlue, false,
      "applied \xCE\xB4r", thick);
  auto rudder_cmd = series_of(
      t, time, [](const telemetry::Sample& s) { return s.rudder_cmd * common::kDegPerRad; }, kVermillion,
      true, "commanded", thin);
  if (nonzero(rudder) || nonzero(rudder_cmd)) {
    figures.write("rudder.png",
                  {time_chart(t0, t1, "Rudder", "rudder \xCE\xB4r [\xC2\xB0]", false, {rudder, rudder_cmd})});
  }
  figures.write(
      "speed.png",
      {time_chart(t0, t1, "Surge speed", "surge speed u [m/s]", false,
                  {series_of(
                       t, time, [](const telemetry::Sample& s) { return s.u; }, kBlue, false, "u", thick),
                   series_of(
                       t, time, [](const telemetry::Sample& s) { return s.speed_ref; }, kVermillion, true,
                       "reference", thin)}),
       time_chart(t0, t1, "Propeller thrust", "thrust [N]", false,
                  {series_of(
                       t, time, [](const telemetry::Sample& s) { return s.thrust; }, kGreen, false, "applied",
                       thick),
                   series_of(
                       t, time, [](const telemetry::Sample& s) { return s.thrust_cmd; }, kVermillion, true,
                       "commanded", thin)})});

  // Trajectories (thesis Figs 2.2-2.4): depth against north, and the horizontal path at equal scales.
  {
    ChartSpec xz;
    xz.title = "Trajectory in the vertical plane";
    xz.x.label = "north x [m]";
    xz.y.label = "depth z [m]";
    xz.y.inverted = true;
    xz.series = {series_of(
        t, [](const telemetry::Sample& s) { return s.x; }, [](const telemetry::Sample& s) { return s.z; },
        kBlue, false, "vehicle", thick)};
    ChartSeries ref = series_of(
        t, [](const telemetry::Sample& s) { return s.x; },
        [](const telemetry::Sample& s) { return s.depth_ref; }, kVermillion, true, "reference", thin);
    if (has_data(ref)) xz.series.push_back(ref);
    figures.write("trajectory_xz.png", {xz});

    ChartSpec xy;
    xy.title = "Trajectory in the horizontal plane";
    xy.x.label = "north x [m]";
    xy.y.label = "east y [m]";
    xy.series = {series_of(
        t, [](const telemetry::Sample& s) { return s.x; }, [](const telemetry::Sample& s) { return s.y; },
        kBlue, false, "vehicle", thick)};
    // Equal metres per pixel on both axes so a turning circle looks like a circle.
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
    for (const auto& s : t.samples) {
      x_lo = std::min(x_lo, s.x);
      x_hi = std::max(x_hi, s.x);
      y_lo = std::min(y_lo, s.y);
      y_hi = std::max(y_hi, s.y);
    }
    const double plot_aspect = (options.width - 200.0) / (options.height - 190.0);  // margins of draw_chart
    const double span = std::max({x_hi - x_lo, (y_hi - y_lo) * plot_aspect, 1.0}) * 1.08;
    const double xc = 0.5 * (x_lo + x_hi), yc = 0.5 * (y_lo + y_hi);
    xy.x.min = xc - 0.5 * span;
    xy.x.max = xc + 0.5 * span;
    xy.y.min = yc - 0.5 * span / plot_aspect;
    xy.y.max = yc + 0.5 * span / plot_aspect;
    figures.write("trajectory_xy.png", {xy});
  }

  // The controller's explaining signals on one or two pages; a fuzzy loop's rule firings are its rule
  // table instead (49 stacked charts, most flat at zero, would say less than the table's one page).
  const auto rules = rule_activity(t);
  for (const SignalPage& page : controller_signal_pages(t, options.signals_per_figure)) {
    std::vector<ChartSpec> charts;
    for (std::size_t i = 0; i < page.signals.size(); ++i) {
      const std::size_t k = page.signals[i];
      const auto [name, unit] = split_unit(t.signal_names[k]);
      auto spec = time_chart(
          t0, t1, i == 0 ? page.title : "", name + " " + unit, false,
          {series_of(
              t, time,
              [k](const telemetry::Sample& s) { return k < s.signals.size() ? s.signals[k] : std::nan(""); },
              kSeries[i % std::size(kSeries)], false, name, thick)});
      spec.y.ticks = 4;
      if (i + 1 < page.signals.size()) spec.x.label.clear();
      charts.push_back(spec);
    }
    figures.write(page.file, charts);
  }
  if (rules) figures.write_rules(*rules);  // a fuzzy loop: which rules did the work
  return figures.written();
}

}  // namespace divesim::render
