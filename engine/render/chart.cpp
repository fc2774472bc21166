#include "render/chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/ticks.hpp"

namespace divesim::render {
namespace {

AxisTicks axis_ticks(const ChartAxis& axis, ValueRange data) {
  if (!data.valid()) data = {0.0, 1.0};
  double lo = axis.min.value_or(data.lo);
  double hi = axis.max.value_or(data.hi);
  if (!axis.min || !axis.max) {  // a little air around the data
    const double pad = 0.05 * (hi - lo);
    if (!axis.min) lo -= pad;
    if (!axis.max) hi += pad;
  }
  if (axis.decades) {
    AxisTicks ticks{lo, hi, 1.0, {}};
    for (double d = std::ceil(lo - 1e-9); d <= hi + 1e-9; d += 1.0) ticks.values.push_back(d);
    return ticks;
  }
  AxisTicks ticks = nice_ticks(lo, hi, axis.ticks);
  // The axis spans the (padded) data or the fixed limits exactly, as in most plotting tools; only the
  // ticks inside it are kept. Snapping the range out to whole ticks can waste a third of the plot.
  if (hi - lo > 1e-12 * std::max(1.0, std::abs(lo))) {
    ticks.lo = lo;
    ticks.hi = hi;
  }
  std::erase_if(ticks.values, [&](double v) {
    return v < ticks.lo - 1e-9 * ticks.step || v > ticks.hi + 1e-9 * ticks.step;
  });
  return ticks;
}

// Keeps at most two points (min and max) per pixel column so long records stay cheap and spikes survive.
std::vector<ImVec2> decimate(const ChartFrame& f, const ChartSeries& s) {
  std::vector<ImVec2> out;
  const std::size_t n = std::min(s.x.size(), s.y.size());
  out.reserve(std::min<std::size_t>(n, 4096));
  int column = std::numeric_limits<int>::min();
  ImVec2 lo, hi;
  std::size_t lo_i = 0, hi_i = 0;
  auto flush = [&] {
    if (column == std::numeric_limits<int>::min()) return;
    if (lo_i <= hi_i) {
      out.push_back(lo);
      if (hi_i != lo_i) out.push_back(hi);
    } else {
      out.push_back(hi);
      out.push_back(lo);
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    const ImVec2 p = f.to_screen(s.x[i], s.y[i]);
    const int c = static_cast<int>(std::floor(p.x));
    if (c != column) {
      flush();
      column = c;
      lo = hi = p;
      lo_i = hi_i = i;
    } else {
      if (p.y < lo.y) {
        lo = p;
        lo_i = i;
      }
      if (p.y > hi.y) {
        hi = p;
        hi_i = i;
      }
    }
  }
  flush();
  return out;
}

// Drops the points a polyline passes within `tolerance` pixels of anyway (Ramer-Douglas-Peucker): a
// smooth record of a thousand samples becomes a few dozen segments that draw the same pixels, and each
// anti-aliased segment is several triangles a CPU rasterizer has to set up (the HUD's strip charts are
// redrawn every frame).
std::vector<ImVec2> simplify(const std::vector<ImVec2>& points, float tolerance) {
  if (points.size() < 3) return points;
  std::vector<bool> keep(points.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, points.size() - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    const ImVec2 pa = points[a], pb = points[b];
    const float dx = pb.x - pa.x, dy = pb.y - pa.y;
    const float length2 = dx * dx + dy * dy;
    float worst = -1.0F;
    std::size_t worst_i = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      // Distance to the segment, not its line: a path that doubles back (x-y tracks) keeps its turn.
      const float u =
          length2 > 0.0F
              ? std::clamp(((points[i].x - pa.x) * dx + (points[i].y - pa.y) * dy) / length2, 0.0F, 1.0F)
              : 0.0F;
      const float d = std::hypot(points[i].x - (pa.x + u * dx), points[i].y - (pa.y + u * dy));
      if (d > worst) {
        worst = d;
        worst_i = i;
      }
    }
    if (worst > tolerance) {
      keep[worst_i] = true;
      spans.emplace_back(a, worst_i);
      spans.emplace_back(worst_i, b);
    }
  }
  std::vector<ImVec2> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) out.push_back(points[i]);
  }
  return out;
}

void add_polyline(ImDrawList* list, const std::vector<ImVec2>& points, ImU32 colour, float thickness) {
  // Chunks keep each call well inside ImGui's 16-bit index range.
  constexpr std::size_t kChunk = 1500;
  for (std::size_t start = 0; start + 1 < points.size(); start += kChunk - 1) {
    const std::size_t count = std::min(kChunk, points.size() - start);
    list->AddPolyline(points.data() + start, static_cast<int>(count), colour, ImDrawFlags_None, thickness);
  }
}

void add_dashed_polyline(ImDrawList* list, const std::vector<ImVec2>& points, ImU32 colour, float thickness) {
  const float dash = 5.0F * thickness + 4.0F;
  const float gap = 0.6F * dash;
  float phase = 0.0F;  // distance along the current dash or gap
  bool drawing = true;
  std::vector<ImVec2> run;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    ImVec2 a = points[i];
    const ImVec2 b = points[i + 1];
    float remaining = std::hypot(b.x - a.x, b.y - a.y);
    if (drawing && run.empty()) run.push_back(a);
    while (remaining > 0.0F) {
      const float left = (drawing ? dash : gap) - phase;
      if (remaining < left) {
        phase += remaining;
        if (drawing) run.push_back(b);
        break;
      }
      const float s = left / remaining;
      a = ImVec2(a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s);
      remaining -= left;
      phase = 0.0F;
      if (drawing) {
        run.push_back(a);
        add_polyline(list, run, colour, thickness);
        run.clear();
      } else {
        run.push_back(a);
      }
      drawing = !drawing;
    }
  }
  if (drawing && run.size() > 1) add_polyline(list, run, colour, thickness);
}

// One quad per interval between finite neighbours, without ImGui's anti-aliased fringe: the fringes
// of adjacent quads would overlap into faint seams (the figures are multisampled anyway).
void add_band(ImDrawList* list, const ChartFrame& f, const ChartBand& band) {
  const ImDrawListFlags flags = list->Flags;
  list->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  const std::size_t n = std::min({band.x.size(), band.lo.size(), band.hi.size()});
  auto finite = [&](std::size_t i) {
    return std::isfinite(band.x[i]) && std::isfinite(band.lo[i]) && std::isfinite(band.hi[i]);
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (!finite(i) || !finite(i + 1)) continue;
    list->AddQuadFilled(f.to_screen(band.x[i], band.lo[i]), f.to_screen(band.x[i + 1], band.lo[i + 1]),
                        f.to_screen(band.x[i + 1], band.hi[i + 1]), f.to_screen(band.x[i], band.hi[i]),
                        band.colour);
  }
  list->Flags = flags;
}

// A tick's label: the value, or for a decade axis the quantity 10^value.
std::string tick_text(const ChartAxis& axis, double value, double step) {
  if (!axis.decades) return format_tick(value, step);
  const double q = std::pow(10.0, value);
  return format_tick(q, std::min(1.0, q));
}

ImFont* or_default(ImFont* font) {
  return font != nullptr ? font : ImGui::GetFont();
}

}  // namespace

ImVec2 ChartFrame::to_screen(double x, double y) const {
  const double sx = (x - x_lo) / (x_hi - x_lo);
  double sy = (y - y_lo) / (y_hi - y_lo);
  if (!y_inverted) sy = 1.0 - sy;
  return ImVec2(plot_min.x + static_cast<float>(sx) * (plot_max.x - plot_min.x),
                plot_min.y + static_cast<float>(sy) * (plot_max.y - plot_min.y));
}

void add_vertical_text(ImDrawList* list, ImFont* font, ImVec2 centre, ImU32 colour, const std::string& text) {
  font = or_default(font);
  const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9F, 0.0F, text.c_str());
  // ImGui drops glyphs outside the clip rectangle before we get to turn them, so lay the text out where
  // it surely fits (from the clip rectangle's left edge), then turn it about its own centre and move it.
  const ImVec2 origin(list->GetClipRectMin().x + 1.0F, centre.y - 0.5F * size.y);
  const ImVec2 own_centre(origin.x + 0.5F * size.x, centre.y);
  const int first = list->VtxBuffer.Size;
  list->AddText(font, font->FontSize, origin, colour, text.c_str());
  for (int i = first; i < list->VtxBuffer.Size; ++i) {  // turn 90 degrees counter-clockwise (screen y down)
    ImVec2& p = list->VtxBuffer[i].pos;
    const float dx = p.x - own_centre.x;
    const float dy = p.y - own_centre.y;
    p = ImVec2(centre.x + dy, centre.y - dx);
  }
}

ChartFrame draw_chart(ImDrawList* list, ImVec2 min, ImVec2 max, const ChartSpec& spec,
                      const ChartStyle& style) {
  return draw_chart(ChartLists{list, list}, min, max, spec, style);
}

ChartFrame draw_chart(const ChartLists& lists, ImVec2 min, ImVec2 max, const ChartSpec& spec,
                      const ChartStyle& style) {
  ImDrawList* list = lists.axes;
  ImDrawList* data = lists.data;
  ImFont* title_font = or_default(style.title_font);
  ImFont* label_font = or_default(style.label_font);
  ImFont* tick_font = or_default(style.tick_font);
  ValueRange xr, yr;
  for (const auto& s : spec.series) {
    for (double v : s.x) xr.add(v);
    for (double v : s.y) yr.add(v);
  }
  for (const auto& b : spec.bands) {
    for (double v : b.x) xr.add(v);
    for (const auto* edge : {&b.lo, &b.hi}) {
      for (double v : *edge) yr.add(v);
    }
  }
  const AxisTicks xt = axis_ticks(spec.x, xr);
  const AxisTicks yt = axis_ticks(spec.y, yr);

  // Margins from what has to fit: y tick labels and label on the left, x ticks and label below, title above.
  float widest_y_tick = 0.0F;
  for (double v : yt.values) {
    const auto text = tick_text(spec.y, v, yt.step);
    widest_y_tick =
        std::max(widest_y_tick, tick_font->CalcTextSizeA(tick_font->FontSize, 1e9F, 0.0F, text.c_str()).x);
  }
  const float pad = style.padding;
  const float left = pad + (spec.y.label.empty() ? 0.0F : label_font->FontSize + pad * 0.6F) + widest_y_tick +
                     style.tick_length + 4.0F;
  const float bottom = pad + tick_font->FontSize + style.tick_length + 4.0F +
                       (spec.x.label.empty() ? 0.0F : label_font->FontSize + pad * 0.4F);
  const float top = pad + (spec.title.empty() ? 0.0F : title_font->FontSize + pad * 0.6F);
  const float right = pad + 0.5F * tick_font->CalcTextSizeA(tick_font->FontSize, 1e9F, 0.0F, "0000").x;

  list->AddRectFilled(min, max, style.background, style.rounding);
  ChartFrame f{ImVec2(min.x + left, min.y + top),
               ImVec2(max.x - right, max.y - bottom),
               xt.lo,
               xt.hi,
               yt.lo,
               yt.hi,
               spec.y.inverted};
  list->AddRectFilled(f.plot_min, f.plot_max, style.plot_background);

  if (!spec.title.empty()) {
    const ImVec2 size = title_font->CalcTextSizeA(title_font->FontSize, 1e9F, 0.0F, spec.title.c_str());
    list->AddText(title_font, title_font->FontSize,
                  ImVec2(0.5F * (f.plot_min.x + f.plot_max.x - size.x), min.y + pad), style.text,
                  spec.title.c_str());
  }
  // Grid and ticks.
  ImDrawList* x_axis = lists.x_axis != nullptr ? lists.x_axis : list;
  if (spec.x.decades) {  // 2..9 of each decade, lighter than the decades' lines
    const ImU32 minor = IM_COL32(238, 239, 243, 255);
    for (double d = std::floor(xt.lo); d < xt.hi; d += 1.0) {
      for (int k = 2; k <= 9; ++k) {
        const double v = d + std::log10(static_cast<double>(k));
        if (v <= xt.lo || v >= xt.hi) continue;
        const float x = f.to_screen(v, yt.lo).x;
        x_axis->AddLine(ImVec2(x, f.plot_min.y), ImVec2(x, f.plot_max.y), minor, 1.0F);
      }
    }
  }
  for (double v : xt.values) {
    const float x = f.to_screen(v, yt.lo).x;
    x_axis->AddLine(ImVec2(x, f.plot_min.y), ImVec2(x, f.plot_max.y), style.grid, 1.0F);
    x_axis->AddLine(ImVec2(x, f.plot_max.y), ImVec2(x, f.plot_max.y + style.tick_length), style.frame, 1.0F);
    const auto text = tick_text(spec.x, v, xt.step);
    const ImVec2 size = tick_font->CalcTextSizeA(tick_font->FontSize, 1e9F, 0.0F, text.c_str());
    x_axis->AddText(tick_font, tick_font->FontSize,
                    ImVec2(x - 0.5F * size.x, f.plot_max.y + style.tick_length + 3.0F), style.text,
                    text.c_str());
  }
  for (double v : yt.values) {
    const float y = f.to_screen(xt.lo, v).y;
    list->AddLine(ImVec2(f.plot_min.x, y), ImVec2(f.plot_max.x, y), style.grid, 1.0F);
    list->AddLine(ImVec2(f.plot_min.x - style.tick_length, y), ImVec2(f.plot_min.x, y), style.frame, 1.0F);
    const auto text = tick_text(spec.y, v, yt.step);
    const ImVec2 size = tick_font->CalcTextSizeA(tick_font->FontSize, 1e9F, 0.0F, text.c_str());
    list->AddText(tick_font, tick_font->FontSize,
                  ImVec2(f.plot_min.x - style.tick_length - 4.0F - size.x, y - 0.5F * size.y), style.text,
                  text.c_str());
  }
  if (!spec.x.label.empty()) {
    const ImVec2 size = label_font->CalcTextSizeA(label_font->FontSize, 1e9F, 0.0F, spec.x.label.c_str());
    list->AddText(label_font, label_font->FontSize,
                  ImVec2(0.5F * (f.plot_min.x + f.plot_max.x - size.x), max.y - pad - label_font->FontSize),
                  style.text, spec.x.label.c_str());
  }
  if (!spec.y.label.empty()) {
    add_vertical_text(list, label_font,
                      ImVec2(min.x + pad + 0.5F * label_font->FontSize, 0.5F * (f.plot_min.y + f.plot_max.y)),
                      style.text, spec.y.label);
  }
  // Data, clipped to the plot area.
  data->PushClipRect(f.plot_min, f.plot_max, true);
  for (const auto& b : spec.bands) add_band(data, f, b);
  for (const auto& s : spec.series) {
    const auto points = simplify(decimate(f, s), 0.25F);
    if (s.dashed) {
      add_dashed_polyline(data, points, s.colour, s.thickness);
    } else {
      add_polyline(data, points, s.colour, s.thickness);
    }
  }
  data->PopClipRect();
  data->AddRect(f.plot_min, f.plot_max, style.frame, 0.0F, ImDrawFlags_None, 1.0F);

  // Legend in the top-right corner of the plot.
  std::vector<const ChartSeries*> labelled;
  for (const auto& s : spec.series) {
    if (!s.label.empty()) labelled.push_back(&s);
  }
  std::vector<const ChartBand*> labelled_bands;
  for (const auto& b : spec.bands) {
    if (!b.label.empty()) labelled_bands.push_back(&b);
  }
  if (spec.legend && (!labelled.empty() || !labelled_bands.empty())) {
    const float line = tick_font->FontSize * 1.35F;
    const float swatch = tick_font->FontSize * 2.0F;
    float widest = 0.0F;
    for (const auto* s : labelled) {
      widest =
          std::max(widest, tick_font->CalcTextSizeA(tick_font->FontSize, 1e9F, 0.0F, s->label.c_str()).x);
    }
    for (const auto* b : labelled_bands) {
      widest =
          std::max(widest, tick_font->CalcTextSizeA(tick_font->FontSize, 1e9F, 0.0F, b->label.c_str()).x);
    }
    const float box_w = swatch + widest + 3.0F * pad * 0.6F;
    const float box_h = line * static_cast<float>(labelled.size() + labelled_bands.size()) + pad * 0.6F;
    const ImVec2 box_max(f.plot_max.x - pad * 0.6F, f.plot_min.y + pad * 0.6F + box_h);
    const ImVec2 box_min(box_max.x - box_w, f.plot_min.y + pad * 0.6F);
    data->AddRectFilled(box_min, box_max, style.legend_background, 3.0F);
    data->AddRect(box_min, box_max, style.grid, 3.0F);
    float y = box_min.y + pad * 0.3F;
    for (const auto* s : labelled) {
      const float mid = y + 0.5F * line;
      const ImVec2 a(box_min.x + pad * 0.6F, mid);
      const ImVec2 b(a.x + swatch, mid);
      if (s->dashed) {
        add_dashed_polyline(data, {a, b}, s->colour, s->thickness);
      } else {
        data->AddLine(a, b, s->colour, s->thickness);
      }
      data->AddText(tick_font, tick_font->FontSize,
                    ImVec2(b.x + pad * 0.6F, mid - 0.5F * tick_font->FontSize), style.text, s->label.c_str());
      y += line;
    }
    for (const auto* band : labelled_bands) {
      const ImVec2 a(box_min.x + pad * 0.6F, y + 0.2F * line);
      const ImVec2 b(a.x + swatch, y + 0.8F * line);
      data->AddRectFilled(a, b, band->colour);
      data->AddText(tick_font, tick_font->FontSize,
                    ImVec2(b.x + pad * 0.6F, y + 0.5F * line - 0.5F * tick_font->FontSize), style.text,
                    band->label.c_str());
      y += line;
    }
  }
  return f;
}

}  // namespace divesim::render
