// [reference] section of a scenario: the surge-speed reference and the depth and pitch profiles the
// closed loop tracks.
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_sections.hpp"

namespace divesim::scenario::sections {

ReferenceConfig parse_reference(TableReader section) {
  ReferenceConfig r;
  r.speed = section.optional_number("speed_m_s", Range::closed(0, 10), "m/s");
  double previous = -1.0;
  for (TableReader e : section.array_of_tables("depth")) {
    DepthPoint p;
    p.t = e.number("t_s", Range::non_negative(), "s");
    p.depth = e.number("depth_m", Range::closed(0, 11000), "m");
    p.rate = e.optional_number("rate_m_s", Range::open_closed(0, 10), "m/s");
    if (p.t <= previous)
      e.error("t_s", "expected a time after the previous depth point's " + common::format_number(previous) +
                         " s, got " + common::format_number(p.t));
    previous = p.t;
    r.depth.push_back(p);
  }
  previous = -1.0;
  for (TableReader e : section.array_of_tables("pitch")) {
    PitchPoint p;
    p.t = e.number("t_s", Range::non_negative(), "s");
    p.pitch = common::deg_to_rad(e.number("pitch_deg", Range::closed(-90, 90), "deg"));
    if (p.t <= previous)
      e.error("t_s", "expected a time after the previous pitch point's " + common::format_number(previous) +
                         " s, got " + common::format_number(p.t));
    previous = p.t;
    r.pitch.push_back(p);
  }
  return r;
}

void write_depth_points(const std::vector<DepthPoint>& points, std::string_view table, TomlWriter& out) {
  for (const auto& p : points) {
    out.array_table(table);
    out.number("t_s", p.t);
    out.number("depth_m", p.depth);
    if (p.rate) out.number("rate_m_s", *p.rate);
  }
}

void write_reference(const ReferenceConfig& r, TomlWriter& out) {
  if (!r.speed && r.depth.empty() && r.pitch.empty()) return;
  out.table("reference");
  if (r.speed) out.number("speed_m_s", *r.speed);
  write_depth_points(r.depth, "reference.depth", out);
  for (const auto& p : r.pitch) {
    out.array_table("reference.pitch");
    out.number("t_s", p.t);
    out.raw("pitch_deg", common::format_degrees_exact(p.pitch));
  }
}

}  // namespace divesim::scenario::sections
