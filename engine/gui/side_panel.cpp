#include "gui/side_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "common/units.hpp"
#include "control/registry.hpp"
#include "gui/parameter_panel.hpp"

namespace divesim::gui {

std::string number_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

namespace {

const char* role_text(control::ControllerRole role) {
  switch (role) {
    case control::ControllerRole::Pitch:
      return "pitch loop";
    case control::ControllerRole::Depth:
      return "depth control";
    case control::ControllerRole::DepthOuter:
      return "depth outer loop";
  }
  return "";
}

void run_section(const PanelState& s, std::vector<UiCommand>& out) {
  const LiveSession& session = *s.session;
  const auto& sim = session.simulation();
  ImGui::Text("t = %.1f s of %.0f s", session.time(), sim.scenario().duration);
  if (sim.status() == sim::RunStatus::Finished) ImGui::TextColored(ImVec4(0.5F, 0.9F, 0.5F, 1), "finished");
  if (sim.status() == sim::RunStatus::Failed)
    ImGui::TextColored(ImVec4(1, 0.4F, 0.3F, 1), "stopped: %s", sim.telemetry().stop_reason.c_str());
  if (ImGui::Button(s.pace.paused ? "Resume" : "Pause", ImVec2(80, 0)))
    out.push_back({s.pace.paused ? Verb::resume : Verb::pause, {}});
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.pace.paused);
  if (ImGui::Button("Step", ImVec2(60, 0))) out.push_back({Verb::step, {}});
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(60, 0))) out.push_back({Verb::reset, {}});
  ImGui::SameLine();
  ImGui::TextDisabled("%.0f fps", s.frames_per_second);

  static const char* kLabels[] = {"real time", "2x", "5x", "10x", "50x", "as fast as possible"};
  static const char* kArgs[] = {"realtime", "2", "5", "10", "50", "max"};
  int current = 0;
  if (s.pace.as_fast_as_possible)
    current = 5;
  else
    for (int i = 1; i < 5; ++i)
      if (s.pace.factor == std::stod(kArgs[i])) current = i;
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::Combo("##speed", &current, kLabels, 6)) out.push_back({Verb::speed, {kArgs[current]}});
}

// Under the run controls, so the outcome of Save, Record or a refused value is seen wherever the
// panel is scrolled and however long the controller's parameter list is.
void status_line(const PanelState& s) {
  if (s.status.empty()) return;
  const ImVec4 info(0.55F, 0.85F, 1.0F, 1.0F), error(1.0F, 0.45F, 0.35F, 1.0F);
  ImGui::PushStyleColor(ImGuiCol_Text, s.status_is_error ? error : info);
  ImGui::PushTextWrapPos(0.0F);
  ImGui::TextUnformatted(s.status.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
}

void reference_section(const PanelState& s, std::vector<UiCommand>& out) {
  const LiveSession& session = *s.session;
  const float width = ImGui::GetContentRegionAvail().x * 0.55F;
  if (session.role() == control::ControllerRole::Pitch) {
    double pitch_deg = session.pitch_reference() * common::kDegPerRad;
    ImGui::SetNextItemWidth(width);
    if (ImGui::InputDouble("pitch [\xC2\xB0]", &pitch_deg, 1.0, 5.0, "%.2f",
                           ImGuiInputTextFlags_EnterReturnsTrue))
      out.push_back({Verb::set, {"reference.pitch_deg", number_text(pitch_deg)}});
  } else {
    double depth = session.depth_reference();
    ImGui::SetNextItemWidth(width);
    if (ImGui::InputDouble("depth [m]", &depth, 1.0, 5.0, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue))
      out.push_back({Verb::set, {"reference.depth", number_text(depth)}});
  }
  double speed = session.speed_reference();
  ImGui::SetNextItemWidth(width);
  if (ImGui::InputDouble("speed [m/s]", &speed, 0.1, 0.5, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue))
    out.push_back({Verb::set, {"reference.speed", number_text(speed)}});
  if (const auto t = session.tuned_live_at()) {
    ImGui::PushTextWrapPos(0.0F);
    ImGui::TextColored(
        ImVec4(1.0F, 0.8F, 0.3F, 1.0F),
        "tuned live from t = %.1f s: the saved file starts with these values; Reset replays it", *t);
    ImGui::PopTextWrapPos();
  }
}

// The speed hold in force: the thrust PI in newtons, or for a vehicle with a propeller the rpm PI;
// its parameters as the run uses them (the written ones, the model's feed-forward, the actuator's
// limits) and its signals at the last control tick, the telemetry's speed_hold.* columns.
void speed_hold_section(const PanelState& s) {
  const sim::SpeedHoldView hold = s.session->speed_hold();
  ImGui::PushTextWrapPos(0.0F);
  ImGui::TextDisabled("%s", hold.rpm
                                ? "propeller shaft speed: n = rpm_per_speed u_d + K_p_rpm e + K_i_rpm int(e)"
                                : "thrust: T = -X_uu u_d|u_d| + K_p e + K_i int(e)");
  ImGui::PopTextWrapPos();
  const auto rows = [](const char* id, std::size_t n, const auto& name, const auto& value, const auto& unit,
                       const auto& description) {
    if (!ImGui::BeginTable(id, 3, ImGuiTableFlags_SizingStretchProp)) return;
    for (std::size_t i = 0; i < n; ++i) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name(i).c_str());
      if (ImGui::IsItemHovered() && !description(i).empty()) ImGui::SetTooltip("%s", description(i).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.6g", value(i));
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", unit(i).c_str());
    }
    ImGui::EndTable();
  };
  rows(
      "##speed_hold_parameters", hold.parameters.size(),
      [&](std::size_t i) { return hold.parameters[i].name; }, [&](std::size_t i) { return hold.values[i]; },
      [&](std::size_t i) { return hold.parameters[i].unit; },
      [&](std::size_t i) { return hold.parameters[i].description; });
  ImGui::Separator();
  rows(
      "##speed_hold_signals", hold.signals.size(), [&](std::size_t i) { return hold.signals[i].name; },
      [&](std::size_t i) { return hold.signal_values[i]; },
      [&](std::size_t i) { return hold.signals[i].unit; },
      [&](std::size_t i) { return hold.signals[i].description; });
}

void controller_section(const PanelState& s, std::vector<UiCommand>& out) {
  const LiveSession& session = *s.session;
  const std::string active(session.controller().name());
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::BeginCombo("##controller", active.c_str())) {
    for (const auto& d : control::registered_controllers()) {
      if (ImGui::Selectable(d.name.c_str(), d.name == active) && d.name != active)
        out.push_back({Verb::controller, {d.name}});
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%s)", d.summary.c_str(), role_text(d.role));
    }
    ImGui::EndCombo();
  }
  ImGui::TextDisabled("%s", role_text(session.role()));
  if (const auto edit = draw_parameter_panel(session.controller()))
    out.push_back({Verb::set, {edit->name, number_text(edit->value)}});
}

void signals_section(const PanelState& s) {
  const auto& telemetry = s.session->simulation().telemetry();
  const auto& now = s.session->simulation().current();
  auto& picked = s.charts->signals;
  for (std::size_t i = 0; i < telemetry.signal_names.size(); ++i) {
    bool on = std::find(picked.begin(), picked.end(), i) != picked.end();
    if (ImGui::Checkbox(telemetry.signal_names[i].c_str(), &on)) {
      if (on)
        picked.push_back(i);
      else
        std::erase(picked, i);
    }
    if (i < now.signals.size()) {
      ImGui::SameLine(ImGui::GetContentRegionAvail().x - 70.0F);
      ImGui::Text("%10.4g", now.signals[i]);
    }
  }
  if (telemetry.signal_names.empty()) ImGui::TextDisabled("no internal signals");
}

void disturbance_section(const PanelState& s, std::vector<UiCommand>& out) {
  const LiveSession& session = *s.session;
  if (!session.has_environment() && !session.has_sensors()) {
    ImGui::TextDisabled("the scenario has no currents, waves or sensors");
    return;
  }
  if (session.has_environment()) {
    bool on = session.environment_on();
    if (ImGui::Checkbox("currents and waves", &on)) out.push_back({Verb::environment, {on ? "on" : "off"}});
  }
  if (session.has_sensors()) {
    bool on = session.sensors_on();
    if (ImGui::Checkbox("sensor noise and estimator", &on))
      out.push_back({Verb::sensors, {on ? "on" : "off"}});
  }
  ImGui::TextDisabled("switching restarts the run");
}

void camera_section(const PanelState& s, std::vector<UiCommand>& out) {
  static const char* kModes[] = {"chase", "side", "orbit", "fixed"};
  int current = static_cast<int>(s.camera);
  ImGui::SetNextItemWidth(120.0F);
  if (ImGui::Combo("##camera", &current, kModes, 4)) out.push_back({Verb::camera, {kModes[current]}});
  ImGui::SameLine();
  if (ImGui::Button("Reset view")) out.push_back({Verb::camera, {kModes[current]}});
  ImGui::TextDisabled("drag: orbit   right-drag: pan   wheel: zoom");
}

void files_section(const PanelState& s, std::vector<UiCommand>& out) {
  const float button = 96.0F;
  auto row = [&](const char* label, std::string* file, Verb verb) {
    ImGui::PushID(label);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - button - ImGui::GetStyle().ItemSpacing.x);
    ImGui::InputText("##file", file);
    ImGui::SameLine();
    if (ImGui::Button(label, ImVec2(button, 0))) out.push_back({verb, {*file}});
    ImGui::PopID();
  };
  row("Save", s.scenario_file, Verb::save);
  row("Record", s.telemetry_file, Verb::record);
  row("Video", s.video_file, Verb::video);
  ImGui::TextDisabled("scenario TOML, telemetry CSV, MP4");
}

}  // namespace

std::vector<UiCommand> draw_side_panel(const PanelState& s, float x, float width, float height,
                                       const render::Fonts& fonts) {
  std::vector<UiCommand> out;
  ImGui::SetNextWindowPos(ImVec2(x, 0.0F));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoTitleBar;
  ImGui::Begin("DiveSim", nullptr, flags);
  ImGui::PushFont(fonts.large);
  ImGui::TextUnformatted(s.session->scenario().name.c_str());
  ImGui::PopFont();
  run_section(s, out);
  status_line(s);
  if (ImGui::CollapsingHeader("Reference", ImGuiTreeNodeFlags_DefaultOpen)) reference_section(s, out);
  if (ImGui::CollapsingHeader(s.session->speed_hold().rpm ? "Speed hold (propeller rpm)###speed_hold"
                                                          : "Speed hold (thrust)###speed_hold"))
    speed_hold_section(s);
  if (ImGui::CollapsingHeader("Controller", ImGuiTreeNodeFlags_DefaultOpen)) controller_section(s, out);
  if (ImGui::CollapsingHeader("Signals to chart")) signals_section(s);
  if (ImGui::CollapsingHeader("Disturbances")) disturbance_section(s, out);
  if (ImGui::CollapsingHeader("Camera")) camera_section(s, out);
  if (ImGui::CollapsingHeader("Save and record", ImGuiTreeNodeFlags_DefaultOpen)) files_section(s, out);
  ImGui::End();
  return out;
}

}  // namespace divesim::gui
