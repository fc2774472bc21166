#include "render/rule_map.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace divesim::render {
namespace {

constexpr std::string_view kFirePrefix = "fire_";

struct RuleName {
  std::string prefix, error_term, rate_term;
};

// "outer.fire_NB_PS[-]" -> {"outer.", "NB", "PS"}; nothing for other names (and for fire_rule12, a rule
// outside the two-input table).
std::optional<RuleName> parse_rule(std::string name) {
  if (const auto unit = name.rfind('['); unit != std::string::npos && name.back() == ']') name.resize(unit);
  const auto fire = name.find(kFirePrefix);
  if (fire == std::string::npos) return std::nullopt;
  const std::string terms = name.substr(fire + kFirePrefix.size());
  const auto split = terms.find('_');
  if (split == std::string::npos || split == 0 || split + 1 == terms.size()) return std::nullopt;
  return RuleName{name.substr(0, fire), terms.substr(0, split), terms.substr(split + 1)};
}

std::size_t term_index(std::vector<std::string>& terms, const std::string& term) {
  const auto found = std::find(terms.begin(), terms.end(), term);
  if (found != terms.end()) return static_cast<std::size_t>(found - terms.begin());
  terms.push_back(term);
  return terms.size() - 1;
}

ImU32 mix_colour(ImU32 a, ImU32 b, float t) {
  const ImVec4 x = ImGui::ColorConvertU32ToFloat4(a), y = ImGui::ColorConvertU32ToFloat4(b);
  return ImGui::ColorConvertFloat4ToU32(
      ImVec4(x.x + (y.x - x.x) * t, x.y + (y.y - x.y) * t, x.z + (y.z - x.z) * t, 1.0F));
}

std::string firing_percent(double fraction) {
  char text[32];
  const double p = 100.0 * fraction;
  if (p == 0.0) return "0";
  std::snprintf(text, sizeof(text), p >= 10.0 ? "%.0f %%" : p >= 1.0 ? "%.1f %%" : "%.2f %%", p);
  return text;
}

void text_centred_at(ImDrawList* list, ImFont* font, ImVec2 centre, ImU32 colour, const std::string& text) {
  const ImVec2 size = font->CalcTextSizeA(font->FontSize, 1e9F, 0.0F, text.c_str());
  list->AddText(font, font->FontSize, ImVec2(centre.x - 0.5F * size.x, centre.y - 0.5F * size.y), colour,
                text.c_str());
}

const ImU32 kMapWhite = IM_COL32(255, 255, 255, 255);
const ImU32 kMapBlue = IM_COL32(0, 114, 178, 255);  // the figures' Okabe-Ito blue, at the strongest rule
const ImU32 kMapInk = IM_COL32(20, 20, 20, 255);
const ImU32 kMapGrey = IM_COL32(110, 110, 110, 255);
const ImU32 kMapGrid = IM_COL32(190, 190, 190, 255);

}  // namespace

std::optional<RuleActivity> rule_activity(const telemetry::Telemetry& telemetry) {
  RuleActivity activity;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> signal_of;  // (row, column) -> signal index
  for (std::size_t k = 0; k < telemetry.signal_names.size(); ++k) {
    const auto rule = parse_rule(telemetry.signal_names[k]);
    if (!rule || (!signal_of.empty() && rule->prefix != activity.prefix)) continue;
    activity.prefix = rule->prefix;
    const std::size_t row = term_index(activity.error_terms, rule->error_term);
    const std::size_t column = term_index(activity.rate_terms, rule->rate_term);
    if (signal_of.emplace(std::pair{row, column}, k).second) activity.signals.push_back(k);
  }
  if (signal_of.empty()) return std::nullopt;
  activity.mean.assign(activity.error_terms.size() * activity.rate_terms.size(),
                       std::numeric_limits<double>::quiet_NaN());
  for (const auto& [cell, k] : signal_of) {
    double sum = 0.0;
    std::size_t count = 0;
    for (const auto& s : telemetry.samples) {
      if (k < s.signals.size() && std::isfinite(s.signals[k])) {
        sum += s.signals[k];
        ++count;
      }
    }
    if (count > 0)
      activity.mean[cell.first * activity.rate_terms.size() + cell.second] = sum / static_cast<double>(count);
  }
  return activity;
}

RuleMapFrame write_rule_map(const RuleActivity& activity, const std::string& title,
                            const std::string& caption, const std::filesystem::path& file, FigurePage& page) {
  RuleMapFrame frame;
  page.write(file, [&](ImDrawList* list, const Fonts& f) {
    const auto w = static_cast<float>(page.width());
    const auto h = static_cast<float>(page.height());

    text_centred_at(list, f.large, ImVec2(0.5F * w, 18.0F + 0.5F * f.large->FontSize), kMapInk, title);
    text_centred_at(
        list, f.regular, ImVec2(0.5F * w, 30.0F + 1.5F * f.large->FontSize), kMapGrey,
        "rows: depth error term e, columns: its rate de/dt; each cell: the rule's mean firing strength");
    const float caption_h = f.small->FontSize + 12.0F;
    list->AddText(f.small, f.small->FontSize, ImVec2(18.0F, h - caption_h + 2.0F), kMapGrey, caption.c_str());

    const auto rows = static_cast<float>(activity.error_terms.size());
    const auto columns = static_cast<float>(activity.rate_terms.size());
    const float top =
        2.0F * f.large->FontSize + 3.0F * f.regular->FontSize + 40.0F;  // title, subtitle, headers
    const float bar_w = 0.16F * w;                                      // colour bar and its labels
    const float label_w = 3.0F * f.bold->FontSize;
    const float cell =
        std::min((h - top - caption_h - 20.0F) / rows, (w - label_w - bar_w - 40.0F) / columns);
    frame.cell_width = frame.cell_height = cell;
    frame.left = std::round(0.5F * (w - bar_w - columns * cell) + 0.5F * label_w);
    frame.top = std::round(top);

    double strongest = 0.0;
    for (const double v : activity.mean) {
      if (std::isfinite(v)) strongest = std::max(strongest, v);
    }
    // The corner of a rule table, then the column and row headers.
    text_centred_at(list, f.small, ImVec2(frame.left - 0.5F * label_w, frame.top - 0.9F * f.bold->FontSize),
                    kMapGrey, "e \\ de/dt");
    for (std::size_t c = 0; c < activity.rate_terms.size(); ++c) {
      text_centred_at(
          list, f.bold,
          ImVec2(frame.left + (static_cast<float>(c) + 0.5F) * cell, frame.top - 0.9F * f.bold->FontSize),
          kMapInk, activity.rate_terms[c]);
    }
    for (std::size_t r = 0; r < activity.error_terms.size(); ++r) {
      const float y = frame.top + static_cast<float>(r) * cell;
      text_centred_at(list, f.bold, ImVec2(frame.left - 0.5F * label_w, y + 0.5F * cell), kMapInk,
                      activity.error_terms[r]);
      for (std::size_t c = 0; c < activity.rate_terms.size(); ++c) {
        const ImVec2 a(frame.left + static_cast<float>(c) * cell, y);
        const ImVec2 b(a.x + cell, a.y + cell);
        const double v = activity.at(r, c);
        if (!std::isfinite(v)) {
          list->AddRectFilled(a, b, IM_COL32(235, 235, 235, 255));
          text_centred_at(list, f.regular, ImVec2(a.x + 0.5F * cell, a.y + 0.5F * cell), kMapGrey,
                          "\xE2\x80\x93");
        } else {
          const float t = strongest > 0.0 ? static_cast<float>(v / strongest) : 0.0F;
          list->AddRectFilled(a, b, mix_colour(kMapWhite, kMapBlue, t));
          text_centred_at(list, f.regular, ImVec2(a.x + 0.5F * cell, a.y + 0.5F * cell),
                          t > 0.55F ? kMapWhite : kMapInk, firing_percent(v));
        }
        list->AddRect(a, b, kMapGrid);
      }
    }
    // The colour scale: white at 0, the blue at the strongest rule's mean.
    const float bar_x = frame.left + columns * cell + 0.25F * bar_w;
    const float bar_bottom = frame.top + rows * cell;
    const ImVec2 bar_min(bar_x, frame.top), bar_max(bar_x + 0.12F * bar_w, bar_bottom);
    list->AddRectFilledMultiColor(bar_min, bar_max, kMapBlue, kMapBlue, kMapWhite, kMapWhite);
    list->AddRect(bar_min, bar_max, kMapGrid);
    const float label_x = bar_max.x + 8.0F;
    list->AddText(f.small, f.small->FontSize, ImVec2(label_x, bar_min.y), kMapInk,
                  firing_percent(strongest).c_str());
    list->AddText(f.small, f.small->FontSize, ImVec2(label_x, bar_max.y - f.small->FontSize), kMapInk, "0");
    list->AddText(f.small, f.small->FontSize, ImVec2(bar_min.x, bar_max.y + 6.0F), kMapGrey, "mean firing");
  });
  return frame;
}

}  // namespace divesim::render
