#include "render/hud.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/chart.hpp"
#include "render/imgui_layer.hpp"
#include "sim/number_format.hpp"

namespace divesim::render {
namespace {

constexpr const char* kDegSign = "\xC2\xB0";
const ImU32 kPanel = IM_COL32(6, 18, 30, 175);
const ImU32 kPanelEdge = IM_COL32(120, 190, 220, 90);
const ImU32 kLabel = IM_COL32(150, 185, 205, 255);
const ImU32 kValue = IM_COL32(245, 250, 255, 255);
const ImU32 kHeading = IM_COL32(255, 214, 64, 255);
const ImU32 kDepthColour = IM_COL32(255, 214, 64, 255);
const ImU32 kReferenceColour = IM_COL32(255, 70, 120, 255);  // as the reference line in the scene
const ImU32 kPitchColour = IM_COL32(110, 220, 255, 255);
const ImU32 kCommandColour = IM_COL32(255, 70, 120, 255);
const ImU32 kWarning = IM_COL32(255, 90, 80, 255);

// value with a fixed number of decimals, an optional forced sign, a prefix and a unit ("cmd +2.50°").
std::string number(double value, int decimals, const char* unit, bool sign = false, const char* prefix = "") {
  if (!std::isfinite(value)) return "-";
  char text[64];
  if (sign) {
    std::snprintf(text, sizeof(text), "%s%+.*f%s", prefix, decimals, value, unit);
  } else {
    std::snprintf(text, sizeof(text), "%s%.*f%s", prefix, decimals, value, unit);
  }
  return text;
}

std::string general(double value) {
  if (!std::isfinite(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return text;
}

// The text, shortened with an ellipsis to fit `width` pixels: long gain and signal names
// ("inner.freeze_when_saturated") must not run into the value column.
std::string fitted(ImFont* font, const std::string& text, float width) {
  auto fits = [&](const std::string& t) { return font->CalcTextSizeA(font->FontSize, 1e9F, 0.0F, t.c_str()).x <= width; };
  if (fits(text)) return text;
  const std::string ellipsis = "\xE2\x80\xA6";
  std::string cut = text;
  while (!cut.empty() && !fits(cut + ellipsis)) {
    // One whole UTF-8 character: its continuation bytes, then its lead byte.
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0U) == 0x80U) cut.pop_back();
    if (!cut.empty()) cut.pop_back();
  }
  return cut + ellipsis;
}

struct Row {
  std::string label, value, extra;
};

}  // namespace

struct Hud::Impl {
  float scale;
  ImGuiLayer imgui;
  const sim::Telemetry* ranges_for = nullptr;
  ValueRange depth_range, pitch_range;

  explicit Impl(int frame_height)
      : scale(static_cast<float>(frame_height) / 720.0F), imgui(std::round(15.0F * scale)) {}

  void whole_run_ranges(const sim::Telemetry& telemetry) {
    if (ranges_for == &telemetry) return;
    ranges_for = &telemetry;
    depth_range = {};
    pitch_range = {};
    for (const auto& s : telemetry.samples) {
      depth_range.add(s.z);
      depth_range.add(s.depth_ref);
      pitch_range.add(s.pitch * sim::kDegPerRad);
      pitch_range.add(s.pitch_cmd * sim::kDegPerRad);
    }
  }

  // A panel of label / value / extra rows; returns its height.
  float panel(ImDrawList* list, ImVec2 at, float width, const std::string& title, const std::string& subtitle,
              const std::vector<Row>& rows) const {
    const Fonts& f = imgui.fonts();
    const float pad = 10.0F * scale;
    const float line = f.regular->FontSize * 1.32F;
    const float height = pad * 2.0F + f.large->FontSize * 1.25F + (subtitle.empty() ? 0.0F : line) +
                         line * static_cast<float>(rows.size());
    list->AddRectFilled(at, ImVec2(at.x + width, at.y + height), kPanel, 6.0F * scale);
    list->AddRect(at, ImVec2(at.x + width, at.y + height), kPanelEdge, 6.0F * scale);
    float y = at.y + pad;
    list->AddText(f.large, f.large->FontSize, ImVec2(at.x + pad, y), kHeading, title.c_str());
    y += f.large->FontSize * 1.25F;
    if (!subtitle.empty()) {
      list->AddText(f.regular, f.regular->FontSize, ImVec2(at.x + pad, y), kLabel, subtitle.c_str());
      y += line;
    }
    const float value_x = at.x + pad + 0.36F * width;
    const float extra_x = at.x + pad + 0.64F * width;
    for (const auto& row : rows) {
      // A row without a value (a note such as "no gains or signals recorded") has the panel's whole width.
      const float label_width = row.value.empty() ? width - 2.0F * pad : value_x - at.x - pad - 0.5F * pad;
      const std::string label = fitted(f.regular, row.label, label_width);
      list->AddText(f.regular, f.regular->FontSize, ImVec2(at.x + pad, y), kLabel, label.c_str());
      list->AddText(f.bold, f.bold->FontSize, ImVec2(value_x, y), kValue, row.value.c_str());
      if (!row.extra.empty()) {
        list->AddText(f.regular, f.regular->FontSize, ImVec2(extra_x, y), kLabel, row.extra.c_str());
      }
      y += line;
    }
    return height;
  }

  ChartStyle chart_style() const {
    const Fonts& f = imgui.fonts();
    ChartStyle style;
    style.title_font = f.bold;
    style.label_font = f.small;
    style.tick_font = f.small;
    style.background = kPanel;
    style.plot_background = IM_COL32(0, 0, 0, 0);  // none: one translucent layer is enough (and cheaper)
    style.frame = IM_COL32(150, 185, 205, 200);
    style.grid = IM_COL32(120, 160, 190, 60);
    style.text = IM_COL32(220, 235, 245, 255);
    style.legend_background = IM_COL32(6, 18, 30, 200);
    style.padding = 8.0F * scale;
    style.tick_length = 4.0F * scale;
    style.rounding = 6.0F * scale;
    return style;
  }
};

Hud::Hud(int frame_height) : impl_(std::make_unique<Impl>(frame_height)) {}
Hud::~Hud() = default;

void Hud::draw(const Timeline& timeline, const sim::Sample& now, const std::vector<ScreenLabel>& labels,
               const HudOptions& options, int width, int height, float dt) {
  Impl& m = *impl_;
  const sim::Telemetry& telemetry = timeline.telemetry();
  m.imgui.begin_frame(width, height, dt);
  ImDrawList* list = m.imgui.foreground();
  const Fonts& fonts = m.imgui.fonts();
  const float s = m.scale;
  const float margin = 14.0F * s;

  for (const auto& label : labels) {  // the depth ruler's numbers, with a shadow to read over any background
    const ImU32 colour = ImGui::ColorConvertFloat4ToU32(ImVec4(label.colour[0], label.colour[1], label.colour[2],
                                                               label.colour[3]));
    const ImVec2 at(label.pixel.x(), label.pixel.y() - 0.5F * fonts.small->FontSize);
    list->AddText(fonts.small, fonts.small->FontSize, ImVec2(at.x + 1.0F, at.y + 1.0F), IM_COL32(0, 0, 0, 160),
                  label.text.c_str());
    list->AddText(fonts.small, fonts.small->FontSize, at, colour, label.text.c_str());
  }

  if (options.panels) {
    std::vector<Row> state = {
        {"time", number(now.t, 1, " s"), ""},
        {"depth", number(now.z, 2, " m"), std::isfinite(now.depth_ref) ? number(now.depth_ref, 2, " m", false, "ref ") : ""},
        {"pitch", number(now.pitch * sim::kDegPerRad, 2, kDegSign, true),
         std::isfinite(now.pitch_cmd) ? number(now.pitch_cmd * sim::kDegPerRad, 2, kDegSign, true, "cmd ") : ""},
        {"stern plane", number(now.stern * sim::kDegPerRad, 1, kDegSign, true), number(now.stern_cmd * sim::kDegPerRad, 1, kDegSign, true, "cmd ")},
        {"rudder", number(now.rudder * sim::kDegPerRad, 1, kDegSign, true), ""},
        {"speed u", number(now.u, 3, " m/s"),
         std::isfinite(now.speed_ref) ? number(now.speed_ref, 2, " m/s", false, "ref ") : ""},
        {"heave w", number(now.w, 3, " m/s", true), ""},
        {"thrust", number(now.thrust, 1, " N"), ""},
    };
    m.panel(list, ImVec2(margin, margin), 360.0F * s, telemetry.scenario.empty() ? "DiveSim" : telemetry.scenario,
            "", state);

    std::vector<Row> control;
    for (const auto& [name, value] : telemetry.gains) {
      if (control.size() >= 9) break;
      control.push_back({name, general(value), ""});
    }
    for (std::size_t k = 0; k < telemetry.signal_names.size() && k < now.signals.size() && k < 7; ++k) {
      control.push_back({telemetry.signal_names[k], general(now.signals[k]), ""});
    }
    if (control.empty()) control.push_back({"no gains or signals recorded", "", ""});
    const float panel_width = 320.0F * s;
    m.panel(list, ImVec2(static_cast<float>(width) - margin - panel_width, margin), panel_width, "Controller",
            telemetry.controller.empty() ? "open_loop" : telemetry.controller, control);

    if (!telemetry.complete && now.t >= timeline.end_time() - 1e-9) {
      const std::string text = "run stopped early: " + telemetry.stop_reason;
      const ImVec2 size = fonts.bold->CalcTextSizeA(fonts.bold->FontSize, 1e9F, 0.0F, text.c_str());
      const ImVec2 at(0.5F * (static_cast<float>(width) - size.x), margin);
      list->AddRectFilled(ImVec2(at.x - 8 * s, at.y - 4 * s), ImVec2(at.x + size.x + 8 * s, at.y + size.y + 4 * s),
                          kPanel, 4.0F * s);
      list->AddText(fonts.bold, fonts.bold->FontSize, at, kWarning, text.c_str());
    }
  }

  if (options.charts) {
    m.whole_run_ranges(telemetry);
    const double t_lo = std::max(timeline.start_time(), now.t - options.chart_window_s);
    const double t_hi = t_lo + options.chart_window_s;
    ChartSeries depth{{}, {}, kDepthColour, 2.0F * s, false, "depth"};
    ChartSeries depth_ref{{}, {}, kReferenceColour, 1.6F * s, true, "reference"};
    ChartSeries pitch{{}, {}, kPitchColour, 2.0F * s, false, "pitch"};
    ChartSeries pitch_cmd{{}, {}, kCommandColour, 1.6F * s, true, "command"};
    const auto& samples = telemetry.samples;
    for (std::size_t i = timeline.index_at(t_lo); i < samples.size() && samples[i].t <= now.t; ++i) {
      const auto& x = samples[i];
      depth.x.push_back(x.t);
      depth.y.push_back(x.z);
      depth_ref.x.push_back(x.t);
      depth_ref.y.push_back(x.depth_ref);
      pitch.x.push_back(x.t);
      pitch.y.push_back(x.pitch * sim::kDegPerRad);
      pitch_cmd.x.push_back(x.t);
      pitch_cmd.y.push_back(x.pitch_cmd * sim::kDegPerRad);
    }
    for (auto* series : {&depth, &pitch}) series->x.push_back(now.t);
    depth.y.push_back(now.z);
    pitch.y.push_back(now.pitch * sim::kDegPerRad);

    const float chart_h = 0.25F * static_cast<float>(height);
    const float chart_w = 0.5F * (static_cast<float>(width) - 3.0F * margin);
    const float y0 = static_cast<float>(height) - margin - chart_h;
    auto spec_of = [&](const char* title, const char* y_label, const ValueRange& r, bool inverted,
                       std::vector<ChartSeries> series) {
      ChartSpec spec;
      spec.title = title;
      spec.x = {"t [s]", t_lo, t_hi, false, 6};
      const double pad = 0.08 * std::max(r.hi - r.lo, 0.5);
      spec.y = {y_label, r.lo - pad, r.hi + pad, inverted, 4};
      spec.series = std::move(series);
      return spec;
    };
    const ChartStyle style = m.chart_style();
    const bool has_ref = std::any_of(depth_ref.y.begin(), depth_ref.y.end(), [](double v) { return std::isfinite(v); });
    const bool has_cmd = std::any_of(pitch_cmd.y.begin(), pitch_cmd.y.end(), [](double v) { return std::isfinite(v); });
    std::vector<ChartSeries> depth_series{depth};
    if (has_ref) depth_series.push_back(depth_ref);
    std::vector<ChartSeries> pitch_series{pitch};
    if (has_cmd) pitch_series.push_back(pitch_cmd);
    draw_chart(list, ImVec2(margin, y0), ImVec2(margin + chart_w, y0 + chart_h),
               spec_of("Depth", "z [m]", m.depth_range, true, depth_series), style);
    draw_chart(list, ImVec2(2.0F * margin + chart_w, y0), ImVec2(2.0F * margin + 2.0F * chart_w, y0 + chart_h),
               spec_of("Pitch", "\xCE\xB8 [\xC2\xB0]", m.pitch_range, false, pitch_series), style);
  }
  m.imgui.render();
}

}  // namespace divesim::render
