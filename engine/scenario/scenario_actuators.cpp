// [actuators] section of a scenario: stern plane and rudder (limit, rate, lag) and thrust limits.
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_sections.hpp"

namespace divesim::scenario::sections {
namespace {

// The defaults are docs/model.md §3's common actuator: 25 deg, 10 deg/s, 0.1 s.
constexpr double kDefaultLimitDeg = 25.0;
constexpr double kDefaultRateDegS = 10.0;
constexpr double kDefaultLagS = 0.1;

control::FinLimits parse_fin(TableReader s) {
  control::FinLimits f;
  f.angle_limit =
      common::deg_to_rad(s.number_or("limit_deg", kDefaultLimitDeg, Range::open_closed(0, 90), "deg"));
  // Up to 1e5 deg/s: a fin that is ideal within one physics step (validation against references
  // with ideal actuators).
  f.rate_limit =
      common::deg_to_rad(s.number_or("rate_deg_s", kDefaultRateDegS, Range::open_closed(0, 1e5), "deg/s"));
  f.lag = s.number_or("lag_s", kDefaultLagS, Range::closed(0, 10), "s");
  return f;
}

void write_fin(std::string_view name, const control::FinLimits& f, TomlWriter& out) {
  out.table(name);
  out.raw("limit_deg", common::format_degrees_exact(f.angle_limit));
  out.raw("rate_deg_s", common::format_degrees_exact(f.rate_limit));
  out.number("lag_s", f.lag);
}

}  // namespace

ActuatorsConfig parse_actuators(TableReader s) {
  ActuatorsConfig a;
  a.limits.stern = parse_fin(s.section("stern"));
  a.limits.rudder = parse_fin(s.section("rudder"));
  TableReader thrust = s.section("thrust");
  a.limits.thrust.min = thrust.number_or("min_N", 0.0, Range::closed(-10000, 10000), "N");
  a.limits.thrust.max = thrust.number_or("max_N", 200.0, Range::closed(-10000, 10000), "N");
  if (a.limits.thrust.min > a.limits.thrust.max) {
    thrust.error("max_N", "expected max_N >= min_N = " + common::format_number(a.limits.thrust.min) +
                              " N, got " + common::format_number(a.limits.thrust.max));
  }
  // Vehicles with a propeller (checked against the vehicle in scenario_file.cpp); max_rpm defaults to
  // the vehicle's own saturation there.
  TableReader propeller = s.section("propeller");
  if (const auto max = propeller.optional_number("max_rpm", Range::open_closed(0, 1e5), "rpm"))
    a.limits.propeller.max_rpm = *max;
  a.limits.propeller.time_constant = propeller.number_or("time_constant_s", 0.0, Range::closed(0, 100), "s");
  a.initial_rpm = propeller.optional_number("initial_rpm", Range::closed(-1e5, 1e5), "rpm");
  return a;
}

void write_actuators(const ActuatorsConfig& a, TomlWriter& out) {
  write_fin("actuators.stern", a.limits.stern, out);
  write_fin("actuators.rudder", a.limits.rudder, out);
  // A vehicle with a propeller in rpm refuses [actuators.thrust] (scenario_file.cpp).
  if (a.limits.propeller.max_rpm == 0) {
    out.table("actuators.thrust");
    out.number("min_N", a.limits.thrust.min);
    out.number("max_N", a.limits.thrust.max);
  } else {
    out.table("actuators.propeller");
    out.number("max_rpm", a.limits.propeller.max_rpm);
    out.number("time_constant_s", a.limits.propeller.time_constant);
    if (a.initial_rpm) out.number("initial_rpm", *a.initial_rpm);
  }
}

}  // namespace divesim::scenario::sections
