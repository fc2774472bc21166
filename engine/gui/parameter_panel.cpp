#include "gui/parameter_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "control/controller.hpp"

namespace divesim::gui {

SliderRange slider_range(double min, double max, double value) {
  const double scale = std::max(1.0, std::abs(value));
  double lo = std::isfinite(min) ? min : value - 10.0 * scale;
  double hi = std::isfinite(max) ? max : value + 10.0 * scale;
  // A range spanning decades from a positive floor is tuned by ratio, not by steps.
  const bool logarithmic = lo > 0.0 && hi / lo > 100.0;
  if (!(hi > lo)) hi = lo + 1.0;
  return {lo, hi, logarithmic};
}

double snap_to_kind(control::ParamKind kind, double value) {
  switch (kind) {
    case control::ParamKind::Real:
      return value;
    case control::ParamKind::Integer:
      return std::round(value);
    case control::ParamKind::Flag:
      return value >= 0.5 ? 1.0 : 0.0;
  }
  return value;
}

std::optional<ParameterEdit> draw_parameter_panel(const control::Controller& controller) {
  std::optional<ParameterEdit> edit;
  const auto params = controller.parameters();
  if (params.empty()) {
    ImGui::TextDisabled("this controller has no tunable parameters");
    return edit;
  }
  const float field_width = 92.0F;
  for (const auto& p : params) {
    ImGui::PushID(p.name.c_str());
    double value = controller.get(p.name);
    if (p.kind == control::ParamKind::Flag) {
      bool on = value != 0.0;
      if (ImGui::Checkbox(p.name.c_str(), &on)) edit = ParameterEdit{p.name, on ? 1.0 : 0.0};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description.c_str());
      ImGui::PopID();
      continue;
    }
    const SliderRange r = slider_range(p.min, p.max, value);
    ImGui::TextUnformatted(p.name.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("[%s]", p.unit.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description.c_str());
    double slider = value;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - field_width - ImGui::GetStyle().ItemSpacing.x);
    const ImGuiSliderFlags flags =
        ImGuiSliderFlags_NoInput | (r.logarithmic ? static_cast<int>(ImGuiSliderFlags_Logarithmic) : 0);
    const char* format = p.kind == control::ParamKind::Integer ? "%.0f" : "%.4g";
    if (ImGui::SliderScalar("##slider", ImGuiDataType_Double, &slider, &r.lo, &r.hi, format, flags)) {
      const double snapped = snap_to_kind(p.kind, std::clamp(slider, p.min, p.max));
      if (snapped != value) edit = ParameterEdit{p.name, snapped};
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\nrange %g .. %g %s", p.description.c_str(), p.min, p.max, p.unit.c_str());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field_width);
    double exact = value;
    if (ImGui::InputDouble("##exact", &exact, 0.0, 0.0, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue)) {
      edit = ParameterEdit{p.name, exact};  // out of range: LiveSession refuses it with the range
    }
    ImGui::PopID();
  }
  return edit;
}

}  // namespace divesim::gui
