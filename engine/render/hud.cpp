#include "render/hud.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/units.hpp"
#include "render/chart.hpp"
#include "render/hud_layer_cache.hpp"
#include "render/hud_rows.hpp"
#include "render/imgui_layer.hpp"

namespace divesim::render {
namespace {

constexpr const char* kDegSign = "\xC2\xB0";
// Opaque: about what the translucent panels of before showed over open water, a little darker.
const Eigen::Vector3f kPanel(10.0F / 255.0F, 27.0F / 255.0F, 40.0F / 255.0F);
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

using Row = HudRow;

TextWidth width_in(ImFont* font) {
  return
      [font](const std::string& t) { return font->CalcTextSizeA(font->FontSize, 1e9F, 0.0F, t.c_str()).x; };
}

PixelRect whole_pixels(float x, float y, float width, float height) {
  return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)),
          static_cast<int>(std::lround(width)), static_cast<int>(std::lround(height))};
}

ImVec2 top_left(const PixelRect& r) {
  return {static_cast<float>(r.x), static_cast<float>(r.y)};
}
ImVec2 bottom_right(const PixelRect& r) {
  return {static_cast<float>(r.x + r.width), static_cast<float>(r.y + r.height)};
}

bool overlaps(const PixelRect& r, ImVec2 min, ImVec2 max) {
  return min.x < static_cast<float>(r.x + r.width) && max.x > static_cast<float>(r.x) &&
         min.y < static_cast<float>(r.y + r.height) && max.y > static_cast<float>(r.y);
}

// The state panel's rows.
std::vector<Row> state_rows(const telemetry::Sample& now) {
  return {
      {"time", number(now.t, 1, " s"), ""},
      {"depth", number(now.z, 2, " m"),
       std::isfinite(now.depth_ref) ? number(now.depth_ref, 2, " m", false, "ref ") : ""},
      {"pitch", number(now.pitch * common::kDegPerRad, 2, kDegSign, true),
       std::isfinite(now.pitch_cmd) ? number(now.pitch_cmd * common::kDegPerRad, 2, kDegSign, true, "cmd ")
                                    : ""},
      {"stern plane", number(now.stern * common::kDegPerRad, 1, kDegSign, true),
       number(now.stern_cmd * common::kDegPerRad, 1, kDegSign, true, "cmd ")},
      {"rudder", number(now.rudder * common::kDegPerRad, 1, kDegSign, true), ""},
      {"speed u", number(now.u, 3, " m/s"),
       std::isfinite(now.speed_ref) ? number(now.speed_ref, 2, " m/s", false, "ref ") : ""},
      {"heave w", number(now.w, 3, " m/s", true), ""},
      {"thrust", number(now.thrust, 1, " N"), ""},
  };
}

bool shows_stop_warning(const Timeline& timeline, const telemetry::Sample& now) {
  return !timeline.telemetry().complete && now.t >= timeline.end_time() - 1e-9;
}

std::string stop_warning(const telemetry::Telemetry& telemetry) {
  return "run stopped early: " + telemetry.stop_reason;
}

double depth_of(const telemetry::Sample& x) {
  return x.z;
}
double depth_ref_of(const telemetry::Sample& x) {
  return x.depth_ref;
}
double pitch_of(const telemetry::Sample& x) {
  return x.pitch * common::kDegPerRad;
}
double pitch_cmd_of(const telemetry::Sample& x) {
  return x.pitch_cmd * common::kDegPerRad;
}

// The strip chart's points of one quantity: the recorded samples from t_lo up to now, then (with_now)
// the interpolated state now, so the curve ends where the vehicle is.
void add_recent(ChartSeries& series, const Timeline& timeline, double t_lo, const telemetry::Sample& now,
                double (*value)(const telemetry::Sample&), bool with_now) {
  const auto& samples = timeline.telemetry().samples;
  for (std::size_t i = timeline.index_at(t_lo); i < samples.size() && samples[i].t <= now.t; ++i) {
    series.x.push_back(samples[i].t);
    series.y.push_back(value(samples[i]));
  }
  if (with_now) {
    series.x.push_back(now.t);
    series.y.push_back(value(now));
  }
}

ImU32 packed(const Eigen::Vector3f& rgb) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(rgb.x(), rgb.y(), rgb.z(), 1.0F));
}

// The time span of the strip charts: the run's start, the window's start and its length [s].
struct ChartWindow {
  double start, t_lo, length;
};

}  // namespace

std::vector<OpaquePanel> HudLayout::opaque_panels() const {
  std::vector<OpaquePanel> panels;
  for (const auto& rect : {state, control, warning, chart_strip, comparison, results}) {
    if (rect) panels.push_back({*rect, kPanel});
  }
  return panels;
}

struct Hud::Impl {
  float scale;
  ImGuiLayer imgui;
  HudLayerCache fixed_layer;
  const void* ranges_for = nullptr;  // the telemetry or fleet the ranges are of
  ValueRange depth_range, pitch_range;

  explicit Impl(int frame_height)
      : scale(static_cast<float>(frame_height) / 720.0F), imgui(std::round(kHudFontPx * scale)) {}

  void whole_run_ranges(const telemetry::Telemetry& telemetry) {
    if (ranges_for == &telemetry) return;
    ranges_for = &telemetry;
    depth_range = {};
    pitch_range = {};
    add_to_ranges(telemetry);
  }
  void whole_run_ranges(const Fleet& fleet) {
    if (ranges_for == &fleet) return;
    ranges_for = &fleet;
    depth_range = {};
    pitch_range = {};
    for (std::size_t k = 0; k < fleet.size(); ++k) add_to_ranges(*fleet.member(k).telemetry);
  }
  void add_to_ranges(const telemetry::Telemetry& telemetry) {
    for (const auto& s : telemetry.samples) {
      depth_range.add(s.z);
      depth_range.add(s.depth_ref);
      pitch_range.add(s.pitch * common::kDegPerRad);
      pitch_range.add(s.pitch_cmd * common::kDegPerRad);
    }
  }

  float pad() const { return kPanelPad * scale; }
  float line() const { return imgui.fonts().regular->FontSize * 1.32F; }
  float panel_height(bool subtitle, std::size_t rows) const {
    return pad() * 2.0F + imgui.fonts().large->FontSize * 1.25F + (subtitle ? line() : 0.0F) +
           line() * static_cast<float>(rows);
  }

  // The contents of a panel of label / value / extra rows, and its outline (the scene filled it): what
  // stays the same all run onto `fixed`, the values that change onto `changing`.
  void panel(ImDrawList* fixed, ImDrawList* changing, const PixelRect& rect, const std::string& title,
             const std::string& subtitle, const std::vector<Row>& rows) const {
    const Fonts& f = imgui.fonts();
    const float pad = this->pad();
    const float line = this->line();
    const ImVec2 at = top_left(rect);
    const auto width = static_cast<float>(rect.width);
    fixed->AddRect(at, bottom_right(rect), kPanelEdge);
    float y = at.y + pad;
    fixed->AddText(f.large, f.large->FontSize, ImVec2(at.x + pad, y), kHeading, title.c_str());
    y += f.large->FontSize * 1.25F;
    if (!subtitle.empty()) {
      fixed->AddText(f.regular, f.regular->FontSize, ImVec2(at.x + pad, y), kLabel, subtitle.c_str());
      y += line;
    }
    const float value_x = at.x + pad + kValueColumn * width;
    const float extra_x = at.x + pad + 0.64F * width;
    for (const auto& row : rows) {
      // A row without a value (a note such as "no gains or signals recorded") has the panel's whole width.
      const float label_width = row.value.empty() ? width - 2.0F * pad : value_x - at.x - pad - 0.5F * pad;
      const std::string label = fit_text(row.label, label_width, width_in(f.regular));
      fixed->AddText(f.regular, f.regular->FontSize, ImVec2(at.x + pad, y), kLabel, label.c_str());
      // The value up to the extra column, or to the panel's edge when the row has no extra.
      const float value_width = (row.extra.empty() ? at.x + width - pad : extra_x - 0.5F * pad) - value_x;
      const std::string value = fit_text(row.value, value_width, width_in(f.bold));
      (row.fixed_value ? fixed : changing)
          ->AddText(f.bold, f.bold->FontSize, ImVec2(value_x, y), kValue, value.c_str());
      if (!row.extra.empty()) {
        changing->AddText(f.regular, f.regular->FontSize, ImVec2(extra_x, y), kLabel, row.extra.c_str());
      }
      y += line;
    }
  }

  // The depth ruler's numbers, with a shadow to read over any background; those a panel would cover are
  // left out, like the ruler behind it.
  void screen_labels(ImDrawList* list, const std::vector<ScreenLabel>& labels,
                     const std::vector<OpaquePanel>& panels) const {
    const Fonts& fonts = imgui.fonts();
    for (const auto& label : labels) {
      const ImVec2 at(label.pixel.x(), label.pixel.y() - 0.5F * fonts.small->FontSize);
      const ImVec2 size = fonts.small->CalcTextSizeA(fonts.small->FontSize, 1e9F, 0.0F, label.text.c_str());
      const ImVec2 end(at.x + size.x + 1.0F, at.y + size.y + 1.0F);
      if (std::any_of(panels.begin(), panels.end(),
                      [&](const OpaquePanel& p) { return overlaps(p.rect, at, end); })) {
        continue;
      }
      const ImU32 colour = ImGui::ColorConvertFloat4ToU32(
          ImVec4(label.colour[0], label.colour[1], label.colour[2], label.colour[3]));
      list->AddText(fonts.small, fonts.small->FontSize, ImVec2(at.x + 1.0F, at.y + 1.0F),
                    IM_COL32(0, 0, 0, 160), label.text.c_str());
      list->AddText(fonts.small, fonts.small->FontSize, at, colour, label.text.c_str());
    }
  }

  // The depth and pitch strip charts with these series, their frames and the strip's edge.
  void charts(ImDrawList* fixed, ImDrawList* list, const HudLayout& layout, const ChartWindow& window,
              std::vector<ChartSeries> depth_series, std::vector<ChartSeries> pitch_series, int width) const {
    const double t_hi = window.t_lo + window.length;
    auto spec_of = [&](const char* title, const char* y_label, const ValueRange& r, bool inverted,
                       std::vector<ChartSeries> series) {
      ChartSpec spec;
      spec.title = title;
      spec.x = {"t [s]", window.t_lo, t_hi, false, 6};
      const double pad = 0.08 * std::max(r.hi - r.lo, 0.5);
      spec.y = {y_label, r.lo - pad, r.hi + pad, inverted, 4};
      spec.series = std::move(series);
      return spec;
    };
    const ChartStyle style = chart_style();
    // Once the window scrolls, the time axis moves every frame: it goes with the changing layer, so that
    // the fixed one (HudLayerCache) is not drawn again for every frame of a long run.
    const ChartLists lists{fixed, list, window.t_lo > window.start ? list : fixed};
    draw_chart(lists, top_left(*layout.depth_chart), bottom_right(*layout.depth_chart),
               spec_of("Depth", "z [m]", depth_range, true, std::move(depth_series)), style);
    draw_chart(lists, top_left(*layout.pitch_chart), bottom_right(*layout.pitch_chart),
               spec_of("Pitch", "\xCE\xB8 [\xC2\xB0]", pitch_range, false, std::move(pitch_series)), style);
    for (const auto& chart : {*layout.depth_chart, *layout.pitch_chart}) {
      fixed->AddRect(top_left(chart), bottom_right(chart), kPanelEdge);
    }
    if (layout.chart_strip) {  // the strip's edge against the scene
      const auto y = static_cast<float>(layout.chart_strip->y) + 0.5F;
      fixed->AddLine(ImVec2(0.0F, y), ImVec2(static_cast<float>(width), y), kPanelEdge);
    }
  }

  // Every run's state in its colour: the comparison's panel (Fleet). Names and column heads stay the
  // same all run (the fixed layer), the values change.
  void comparison_panel(ImDrawList* fixed, ImDrawList* changing, const PixelRect& rect, const Fleet& fleet,
                        double t) const {
    const Fonts& f = imgui.fonts();
    const ImVec2 at = top_left(rect);
    const auto width = static_cast<float>(rect.width);
    const float x0 = at.x + pad();
    const float columns[] = {x0, x0 + 0.40F * width, x0 + 0.60F * width, x0 + 0.80F * width};
    fixed->AddRect(at, bottom_right(rect), kPanelEdge);
    float y = at.y + pad();
    const telemetry::Telemetry& lead = *fleet.member(0).telemetry;
    fixed->AddText(f.large, f.large->FontSize, ImVec2(x0, y), kHeading,
                   (lead.scenario.empty() ? std::string("DiveSim") : lead.scenario).c_str());
    y += f.large->FontSize * 1.25F;
    const telemetry::Sample lead_now = fleet.timeline(0).at(t);
    fixed->AddText(f.regular, f.regular->FontSize, ImVec2(x0, y), kLabel, "time");
    changing->AddText(f.bold, f.bold->FontSize, ImVec2(columns[1], y), kValue, number(t, 1, " s").c_str());
    if (std::isfinite(lead_now.depth_ref)) {
      changing->AddText(f.regular, f.regular->FontSize, ImVec2(columns[2], y), kLabel,
                        number(lead_now.depth_ref, 2, " m", false, "reference ").c_str());
    }
    y += line();
    const char* heads[] = {"controller", "depth", "pitch", "stern"};
    for (int c = 0; c < 4; ++c)
      fixed->AddText(f.small, f.small->FontSize, ImVec2(columns[c], y), kLabel, heads[c]);
    y += line();
    for (std::size_t k = 0; k < fleet.size(); ++k) {
      const telemetry::Sample now = fleet.timeline(k).at(t);
      const ImU32 colour = packed(fleet.member(k).colour);
      const float swatch = 0.7F * f.regular->FontSize;
      const float mid = y + 0.5F * f.regular->FontSize;
      fixed->AddRectFilled(ImVec2(x0, mid - 0.5F * swatch), ImVec2(x0 + swatch, mid + 0.5F * swatch), colour);
      const std::string name =
          fit_text(fleet.member(k).label, columns[1] - x0 - swatch - pad(), width_in(f.bold));
      fixed->AddText(f.bold, f.bold->FontSize, ImVec2(x0 + swatch + 0.5F * pad(), y), colour, name.c_str());
      changing->AddText(f.bold, f.bold->FontSize, ImVec2(columns[1], y), kValue,
                        number(now.z, 2, " m").c_str());
      changing->AddText(f.bold, f.bold->FontSize, ImVec2(columns[2], y), kValue,
                        number(now.pitch * common::kDegPerRad, 1, kDegSign, true).c_str());
      changing->AddText(f.bold, f.bold->FontSize, ImVec2(columns[3], y), kValue,
                        number(now.stern * common::kDegPerRad, 1, kDegSign, true).c_str());
      y += line();
    }
    char note[96];
    std::snprintf(note, sizeof(note), "same start point; drawn %.0f m apart for the view", fleet.spacing_m());
    fixed->AddText(f.small, f.small->FontSize, ImVec2(x0, y + 0.2F * line()), kLabel, note);
  }

  // The runs' step-response figures, shown at the end of a comparison.
  void results_table(ImDrawList* fixed, const PixelRect& rect, const Fleet& fleet) const {
    const Fonts& f = imgui.fonts();
    const ImVec2 at = top_left(rect);
    const auto width = static_cast<float>(rect.width);
    const float x0 = at.x + pad();
    const float columns[] = {x0, x0 + 0.52F * width, x0 + 0.74F * width};
    fixed->AddRect(at, bottom_right(rect), kPanelEdge);
    float y = at.y + pad();
    fixed->AddText(f.large, f.large->FontSize, ImVec2(x0, y), kHeading, "Step response");
    y += f.large->FontSize * 1.25F;
    const char* heads[] = {"controller", "t90", "overshoot"};
    for (int c = 0; c < 3; ++c)
      fixed->AddText(f.small, f.small->FontSize, ImVec2(columns[c], y), kLabel, heads[c]);
    y += line();
    for (std::size_t k = 0; k < fleet.size(); ++k) {
      const FleetMember& member = fleet.member(k);
      const std::string name = fit_text(member.label, columns[1] - x0 - pad(), width_in(f.bold));
      fixed->AddText(f.bold, f.bold->FontSize, ImVec2(x0, y), packed(member.colour), name.c_str());
      fixed->AddText(f.bold, f.bold->FontSize, ImVec2(columns[1], y), kValue, member.t90.c_str());
      fixed->AddText(f.bold, f.bold->FontSize, ImVec2(columns[2], y), kValue, member.overshoot.c_str());
      y += line();
    }
  }

  // Ends the frame and draws it: the fixed layer through its cache (once when it changes), then the rest.
  void finish(Hud& hud, ImDrawList* fixed, ImDrawList* list, const std::vector<OpaquePanel>& panels) {
    const ImDrawData& frame = imgui.end_frame();
    if (hud.variant_.cache_fixed_layer) {
      hud.fixed_layer_draws_ += fixed_layer.compose(frame, fixed, panels) ? 1U : 0U;
      imgui.draw({list});
    } else {
      imgui.draw({fixed, list});
    }
  }

  ChartStyle chart_style() const {
    const Fonts& f = imgui.fonts();
    ChartStyle style;
    style.title_font = f.bold;
    style.label_font = f.small;
    style.tick_font = f.small;
    style.background = IM_COL32(0, 0, 0, 0);       // the scene filled the panel
    style.plot_background = IM_COL32(0, 0, 0, 0);  // none: one translucent layer is enough (and cheaper)
    style.frame = IM_COL32(150, 185, 205, 200);
    style.grid = IM_COL32(120, 160, 190, 60);
    style.text = IM_COL32(220, 235, 245, 255);
    style.legend_background = IM_COL32(6, 18, 30, 170);
    style.padding = 8.0F * scale;
    style.tick_length = 4.0F * scale;
    style.rounding = 6.0F * scale;
    return style;
  }
};

Hud::Hud(int frame_height) : impl_(std::make_unique<Impl>(frame_height)) {}
Hud::~Hud() = default;

HudLayout Hud::layout(const Timeline& timeline, const telemetry::Sample& now, int width, int height) const {
  const Impl& m = *impl_;
  const float s = m.scale;
  const float margin = 14.0F * s;
  const auto w = static_cast<float>(width);
  const auto h = static_cast<float>(height);
  HudLayout layout;
  if (variant_.panels) {
    layout.state = whole_pixels(margin, margin, 360.0F * s, m.panel_height(false, state_rows(now).size()));
    const float control_width = kControllerPanelWidth * s;
    layout.control = whole_pixels(w - margin - control_width, margin, control_width,
                                  m.panel_height(true, controller_rows(timeline.telemetry(), now).size()));
    if (shows_stop_warning(timeline, now)) {
      const ImFont* bold = m.imgui.fonts().bold;
      const std::string text = stop_warning(timeline.telemetry());
      const ImVec2 size = bold->CalcTextSizeA(bold->FontSize, 1e9F, 0.0F, text.c_str());
      layout.warning = whole_pixels(0.5F * (w - size.x) - 8.0F * s, margin - 4.0F * s, size.x + 16.0F * s,
                                    size.y + 8.0F * s);
    }
  }
  if (variant_.charts) {
    const float chart_h = 0.25F * h;
    const float chart_w = 0.5F * (w - 3.0F * margin);
    const float y0 = h - margin - chart_h;
    layout.depth_chart = whole_pixels(margin, y0, chart_w, chart_h);
    layout.pitch_chart = whole_pixels(2.0F * margin + chart_w, y0, chart_w, chart_h);
    const int strip_top = layout.depth_chart->y - static_cast<int>(std::lround(margin));
    layout.chart_strip = PixelRect{0, strip_top, width, height - strip_top};
  }
  return layout;
}

void Hud::draw(const Timeline& timeline, const telemetry::Sample& now, const std::vector<ScreenLabel>& labels,
               const HudLayout& layout, const HudOptions& options, int width, int height, float dt) {
  Impl& m = *impl_;
  const telemetry::Telemetry& telemetry = timeline.telemetry();
  m.imgui.begin_frame(width, height, dt);
  // Two layers: what stays the same from frame to frame, kept by HudLayerCache, and what changes, drawn
  // over it. No item of one covers a pixel of an item of the other, so the order between them is free.
  ImDrawList* fixed = m.imgui.background();
  ImDrawList* list = m.imgui.foreground();
  const Fonts& fonts = m.imgui.fonts();
  const float s = m.scale;
  const auto panels = layout.opaque_panels();
  m.screen_labels(list, labels, panels);

  if (layout.state) {
    m.panel(fixed, list, *layout.state, telemetry.scenario.empty() ? "DiveSim" : telemetry.scenario, "",
            state_rows(now));
  }
  if (layout.control) {
    m.panel(fixed, list, *layout.control, "Controller",
            telemetry.controller.empty() ? "open_loop" : telemetry.controller,
            controller_rows(telemetry, now));
  }
  if (layout.warning) {
    const PixelRect& r = *layout.warning;
    list->AddText(fonts.bold, fonts.bold->FontSize,
                  ImVec2(static_cast<float>(r.x) + 8.0F * s, static_cast<float>(r.y) + 4.0F * s), kWarning,
                  stop_warning(telemetry).c_str());
  }

  if (layout.depth_chart && layout.pitch_chart) {
    m.whole_run_ranges(telemetry);
    const double t_lo = std::max(timeline.start_time(), now.t - options.chart_window_s);
    ChartSeries depth{{}, {}, kDepthColour, 2.0F * s, false, "depth"};
    ChartSeries depth_ref{{}, {}, kReferenceColour, 1.6F * s, true, "reference"};
    ChartSeries pitch{{}, {}, kPitchColour, 2.0F * s, false, "pitch"};
    ChartSeries pitch_cmd{{}, {}, kCommandColour, 1.6F * s, true, "command"};
    add_recent(depth, timeline, t_lo, now, &depth_of, true);
    add_recent(depth_ref, timeline, t_lo, now, &depth_ref_of, false);
    add_recent(pitch, timeline, t_lo, now, &pitch_of, true);
    add_recent(pitch_cmd, timeline, t_lo, now, &pitch_cmd_of, false);
    std::vector<ChartSeries> depth_series{depth};
    if (has_data(depth_ref)) depth_series.push_back(depth_ref);
    std::vector<ChartSeries> pitch_series{pitch};
    if (has_data(pitch_cmd)) pitch_series.push_back(pitch_cmd);
    m.charts(fixed, list, layout, {timeline.start_time(), t_lo, options.chart_window_s},
             std::move(depth_series), std::move(pitch_series), width);
  }
  m.finish(*this, fixed, list, panels);
}

HudLayout Hud::layout(const Fleet& fleet, double t, int width, int height) const {
  const Impl& m = *impl_;
  const float s = m.scale;
  const float margin = 14.0F * s;
  HudLayout layout = this->layout(fleet.timeline(0), fleet.timeline(0).at(t), width, height);
  layout.state.reset();
  layout.control.reset();
  layout.warning.reset();
  if (!variant_.panels) return layout;
  const float rows = static_cast<float>(fleet.size());
  const float line = m.line();
  // Title, time and reference, the column heads, one row per run, the note on the offsets.
  const float panel_h = 2.0F * m.pad() + m.imgui.fonts().large->FontSize * 1.25F + line * (rows + 3.0F);
  layout.comparison = whole_pixels(margin, margin, 470.0F * s, panel_h);
  if (t >= fleet.results_from_t) {
    const float table_w = 420.0F * s;
    const float table_h = 2.0F * m.pad() + m.imgui.fonts().large->FontSize * 1.25F + line * (rows + 1.0F);
    const float top =
        layout.depth_chart ? static_cast<float>(layout.depth_chart->y) - margin : static_cast<float>(height);
    const float y = std::max(margin + panel_h + margin, 0.5F * (top - table_h));
    layout.results = whole_pixels(static_cast<float>(width) - margin - table_w, y, table_w, table_h);
  }
  return layout;
}

void Hud::draw(const Fleet& fleet, double t, const std::vector<ScreenLabel>& labels, const HudLayout& layout,
               const HudOptions& options, int width, int height, float dt) {
  Impl& m = *impl_;
  m.imgui.begin_frame(width, height, dt);
  ImDrawList* fixed = m.imgui.background();
  ImDrawList* list = m.imgui.foreground();
  const float s = m.scale;
  const auto panels = layout.opaque_panels();
  m.screen_labels(list, labels, panels);
  if (layout.comparison) m.comparison_panel(fixed, list, *layout.comparison, fleet, t);
  if (layout.results) m.results_table(fixed, *layout.results, fleet);

  if (layout.depth_chart && layout.pitch_chart) {
    m.whole_run_ranges(fleet);
    const Timeline& lead = fleet.timeline(0);
    const double t_lo = std::max(fleet.start_time(), t - options.chart_window_s);
    std::vector<ChartSeries> depth_series, pitch_series;
    ChartSeries depth_ref{{}, {}, kReferenceColour, 1.6F * s, true, "reference"};
    add_recent(depth_ref, lead, t_lo, lead.at(t), &depth_ref_of, false);
    for (std::size_t k = 0; k < fleet.size(); ++k) {
      const ImU32 colour = packed(fleet.member(k).colour);
      const std::string& name = fleet.member(k).label;
      const Timeline& timeline = fleet.timeline(k);
      const telemetry::Sample now = timeline.at(t);
      ChartSeries depth{{}, {}, colour, 2.0F * s, false, name};
      ChartSeries pitch{{}, {}, colour, 2.0F * s, false, name};
      add_recent(depth, timeline, t_lo, now, &depth_of, true);
      add_recent(pitch, timeline, t_lo, now, &pitch_of, true);
      depth_series.push_back(std::move(depth));
      pitch_series.push_back(std::move(pitch));
    }
    if (has_data(depth_ref)) depth_series.push_back(std::move(depth_ref));
    m.charts(fixed, list, layout, {fleet.start_time(), t_lo, options.chart_window_s}, std::move(depth_series),
             std::move(pitch_series), width);
  }
  m.finish(*this, fixed, list, panels);
}

}  // namespace divesim::render
