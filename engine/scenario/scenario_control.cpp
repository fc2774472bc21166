// [control] section of a scenario: which controller, its parameters by name (checked against the
// controller's own list, ranges and units), the speed hold, the controller's rate.
#include <algorithm>
#include <cmath>

#include "common/number_format.hpp"
#include "common/paths.hpp"
#include "common/suggest.hpp"
#include "control/registry.hpp"
#include "control/speed_hold.hpp"
#include "scenario/scenario_sections.hpp"

namespace divesim::scenario::sections {
namespace {

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const auto& d : control::registered_controllers()) names.push_back(d.name);
  return names;
}

// "outer.error_scale" lives in the sub-table [control.params.outer] (TOML dotted keys).
std::pair<TableReader, std::string> locate(TableReader table, const std::string& dotted) {
  std::string rest = dotted;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    table = table.section(rest.substr(0, dot));
    rest = rest.substr(dot + 1);
  }
  return {table, rest};
}

std::string unit_text(const std::string& unit) {
  return unit == "-" ? "" : unit;
}

// Reads every parameter the object declares from table; set() checks what the range cannot (whole
// numbers, flags) and its message is reported at the key.
template <class Object>
std::map<std::string, double> read_parameters(TableReader table, Object& object) {
  std::map<std::string, double> out;
  for (const auto& info : object.parameters()) {
    auto [sub, key] = locate(table, info.name);
    const auto value = sub.optional_number(key, Range::closed(info.min, info.max), unit_text(info.unit));
    if (!value) continue;
    try {
      object.set(info.name, *value);
      out[info.name] = *value;
    } catch (const std::invalid_argument& e) {
      sub.error(key, e.what());
    }
  }
  return out;
}

}  // namespace

std::optional<ControlConfig> parse_control(TableReader section, const std::filesystem::path& scenario_dir) {
  if (!section.present()) return std::nullopt;
  ControlConfig c;
  c.controller = section.string("controller");
  c.rate = section.number_or("rate_hz", 0.0, Range::closed(0, 1000), "Hz");
  c.model_from_vehicle = section.boolean_or("model_from_vehicle", true);
  if (const auto written = section.optional_string("rule_base")) {
    std::string tried;
    if (const auto path = common::find_named_file(*written, scenario_dir, tried)) {
      c.rule_base = *path;
    } else {
      section.error("rule_base", "fuzzy rule base \"" + *written + "\" not found; looked in: " + tried);
    }
  }
  TableReader params = section.section("params");
  TableReader speed = section.section("speed_hold");
  control::SpeedHold hold;
  c.speed_hold = read_parameters(speed, hold);
  // The rpm speed hold of vehicles with a propeller; which set applies is checked against the vehicle
  // (scenario_file.cpp).
  control::PropellerSpeedHold rpm_hold;
  c.speed_hold.merge(read_parameters(speed, rpm_hold));

  const auto names = controller_names();
  if (std::find(names.begin(), names.end(), c.controller) == names.end()) {
    if (section.has("controller")) {
      const std::string message =
          "unknown controller '" + c.controller + "'" + common::did_you_mean(c.controller, names);
      section.error("controller", message + " (`divesim controllers` lists them)");
    }
    return c;  // parameters cannot be checked against an unknown controller
  }
  try {
    auto controller = control::create_controller(c.controller, {}, control::ControllerFiles{c.rule_base});
    c.params = read_parameters(params, *controller);
  } catch (const std::exception& e) {  // a rule base that does not parse
    section.error(section.has("rule_base") ? "rule_base" : "controller", e.what());
  }
  return c;
}

void check_closed_loop(Scenario& s, TableReader root, const std::vector<TableReader>& schedule_readers,
                       bool timing_ok) {
  TableReader control = root.section("control");
  TableReader reference = root.section("reference");
  if (!s.control) {
    if (reference.present())
      reference.table_error("table 'reference': a reference needs a [control] section to track it");
    return;
  }
  ControlConfig& c = *s.control;
  if (timing_ok) {
    if (c.rate == 0.0) c.rate = s.physics.control_rate;
    const double ratio = s.physics.control_rate / c.rate;
    const double whole = std::round(ratio);
    if (whole < 1 || std::abs(ratio - whole) > 1e-9 * whole) {
      control.error("rate_hz",
                    "expected physics.control_rate_hz = " + common::format_number(s.physics.control_rate) +
                        " Hz divided by it to be a whole number, got " + common::format_number(c.rate) +
                        " Hz");
    } else {
      c.control_ticks_per_update = static_cast<std::int64_t>(whole);
    }
    for (const auto& p : s.reference.depth)
      if (p.t > s.duration)
        reference.error("depth",
                        "expected depth points within duration_s = " + common::format_number(s.duration) +
                            " s, got t_s = " + common::format_number(p.t));
    for (const auto& p : s.reference.pitch)
      if (p.t > s.duration)
        reference.error("pitch",
                        "expected pitch points within duration_s = " + common::format_number(s.duration) +
                            " s, got t_s = " + common::format_number(p.t));
  }
  // In closed loop the controller owns the stern plane and the speed hold the thrust.
  for (std::size_t i = 0; i < s.schedule.size() && i < schedule_readers.size(); ++i) {
    TableReader e = schedule_readers[i];
    if (s.schedule[i].stern)
      e.error("stern_deg",
              "the controller commands the stern plane in a closed-loop scenario ([control]); "
              "only rudder_deg may be scheduled");
    if (s.schedule[i].propeller_rpm)
      e.error("propeller_rpm",
              "the speed hold commands the propeller in a closed-loop scenario; set "
              "reference.speed_m_s instead");
    if (s.schedule[i].thrust)
      e.error("thrust_N",
              "the speed hold commands the thrust in a closed-loop scenario; set reference.speed_m_s "
              "instead");
    if (s.schedule[i].speed)
      e.error("speed_m_s",
              "a closed-loop scenario holds reference.speed_m_s; only rudder_deg may be scheduled");
  }
  for (const auto& d : control::registered_controllers()) {
    if (d.name != c.controller) continue;
    if (d.role == control::ControllerRole::DepthOuter)
      control.error("controller", "\"" + d.name +
                                      "\" only turns depth into a pitch command; give it an inner loop, "
                                      "e.g. \"fuzzy_mrac\" or \"fuzzy_pid\"");
    if (d.role == control::ControllerRole::Depth && s.reference.depth.empty())
      root.error("reference",
                 "depth controller \"" + d.name + "\" needs at least one [[reference.depth]] entry");
    if (d.role == control::ControllerRole::Pitch && s.reference.pitch.empty())
      root.error("reference",
                 "pitch controller \"" + d.name + "\" needs at least one [[reference.pitch]] entry");
  }
}

void write_control(const std::optional<ControlConfig>& control, TomlWriter& out) {
  if (!control) return;
  out.table("control");
  out.string("controller", control->controller);
  if (control->rate > 0) out.number("rate_hz", control->rate);
  out.boolean("model_from_vehicle", control->model_from_vehicle);
  if (!control->rule_base.empty()) out.string("rule_base", control->rule_base.string());
  if (!control->params.empty()) {
    out.table("control.params");
    for (const auto& [name, value] : control->params) out.number(name, value);  // dotted keys nest
  }
  if (!control->speed_hold.empty()) {
    out.table("control.speed_hold");
    for (const auto& [name, value] : control->speed_hold) out.number(name, value);
  }
}

}  // namespace divesim::scenario::sections
