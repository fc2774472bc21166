// [[schedule]] entries of a scenario: piecewise-constant open-loop commands.
#include <cmath>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_sections.hpp"

namespace divesim::scenario::sections {

std::vector<ScheduleEntry> parse_schedule(const std::vector<TableReader>& entries) {
  std::vector<ScheduleEntry> out;
  double previous = -1.0;
  for (TableReader e : entries) {
    ScheduleEntry entry;
    entry.t = e.number("t_s", Range::non_negative(), "s");
    // Commands beyond the actuators' stops are allowed (the thesis asks for 86 degrees); the
    // actuator model clamps them, which is the point of those scenarios.
    if (const auto d = e.optional_number("stern_deg", Range::closed(-90, 90), "deg"))
      entry.stern = common::deg_to_rad(*d);
    if (const auto d = e.optional_number("rudder_deg", Range::closed(-90, 90), "deg"))
      entry.rudder = common::deg_to_rad(*d);
    entry.thrust = e.optional_number("thrust_N", Range::closed(-10000, 10000), "N");
    entry.speed = e.optional_number("speed_m_s", Range::open_closed(0, 10), "m/s");
    if (entry.thrust && entry.speed) {
      e.error("speed_m_s",
              "expected either thrust_N or speed_m_s in one entry: the speed hold sets the thrust");
    }
    // Vehicles with a propeller (checked against the vehicle in scenario_file.cpp).
    entry.propeller_rpm = e.optional_number("propeller_rpm", Range::closed(-1e5, 1e5), "rpm");
    // An entry with other keys has misspelt them: the unknown-key message says so.
    if (!entry.stern && !entry.rudder && !entry.thrust && !entry.speed && !entry.propeller_rpm &&
        e.present() && e.size() == (e.has("t_s") ? 1u : 0u)) {
      e.table_error("table '" + e.path() +
                    "': expected at least one of stern_deg, rudder_deg, thrust_N, speed_m_s, propeller_rpm");
    }
    if (entry.t <= previous) {
      e.error("t_s", "expected a time after the previous entry's " + common::format_number(previous) +
                         " s, got " + common::format_number(entry.t));
    }
    if (std::isfinite(entry.t)) previous = entry.t;
    out.push_back(entry);
  }
  return out;
}

void write_schedule(const std::vector<ScheduleEntry>& schedule, TomlWriter& out) {
  for (const auto& e : schedule) {
    out.array_table("schedule");
    out.number("t_s", e.t);
    if (e.stern) out.raw("stern_deg", common::format_degrees_exact(*e.stern));
    if (e.rudder) out.raw("rudder_deg", common::format_degrees_exact(*e.rudder));
    if (e.thrust) out.number("thrust_N", *e.thrust);
    if (e.speed) out.number("speed_m_s", *e.speed);
    if (e.propeller_rpm) out.number("propeller_rpm", *e.propeller_rpm);
  }
}

}  // namespace divesim::scenario::sections
