// [physics] section of a scenario: plant, physics step, control and output rates, seabed.
#include <cmath>
#include <vector>

#include "common/number_format.hpp"
#include "physics/plant_factory.hpp"
#include "scenario/scenario_sections.hpp"

namespace divesim::scenario::sections {
namespace {

// n = a / b as an exact whole number, or nullopt. Rates come from decimal text (1/0.005 =
// 200.00000000000003), so "whole" allows a relative 1e-9.
std::optional<std::int64_t> whole_ratio(double a, double b) {
  const double n = a / b;
  const double r = std::round(n);
  if (r < 1 || std::abs(n - r) > 1e-9 * r) return std::nullopt;
  return static_cast<std::int64_t>(r);
}

}  // namespace

PhysicsConfig parse_physics(TableReader s) {
  PhysicsConfig p;
  const auto kinds = physics::plant_kinds();
  p.plant = s.choice_or("plant", kinds, physics::kDefaultPlantKind);
  p.step = s.number_or("step_s", p.step, Range::open_closed(0, 0.1), "s");
  p.control_rate = s.number_or("control_rate_hz", p.control_rate, Range::open_closed(0, 1000), "Hz");
  p.output_rate = s.number_or("output_rate_hz", p.output_rate, Range::open_closed(0, 1000), "Hz");
  p.seabed = s.boolean_or("seabed", p.seabed);
  p.seabed_depth = s.number_or("seabed_depth_m", p.seabed_depth, Range::open_closed(0, 11000), "m");

  const double physics_rate = 1.0 / p.step;
  const auto n = whole_ratio(physics_rate, p.control_rate);
  if (n) {
    p.physics_steps_per_control = *n;
  } else {
    s.error(
        "control_rate_hz",
        "expected an integer divisor of the physics rate 1/step_s = " + common::format_number(physics_rate) +
            " Hz, got " + common::format_number(p.control_rate) + " Hz (" +
            common::format_number(physics_rate / p.control_rate) + " physics steps per control tick)");
  }
  // Only against a valid control rate: otherwise fixing that one mistake may fix this too.
  if (const auto m = whole_ratio(p.control_rate, p.output_rate); m) {
    p.control_ticks_per_output = *m;
  } else if (n) {
    const bool written = s.has("output_rate_hz");
    s.error("output_rate_hz",
            "expected an integer divisor of control_rate_hz = " + common::format_number(p.control_rate) +
                " Hz, got " + (written ? "" : "the default ") + common::format_number(p.output_rate) +
                " Hz (" + common::format_number(p.control_rate / p.output_rate) +
                " control ticks per sample)");
  }
  return p;
}

void write_physics(const PhysicsConfig& p, TomlWriter& out) {
  out.table("physics");
  out.string("plant", p.plant);
  out.number("step_s", p.step);
  out.number("control_rate_hz", p.control_rate);
  out.number("output_rate_hz", p.output_rate);
  out.boolean("seabed", p.seabed);
  out.number("seabed_depth_m", p.seabed_depth);
}

}  // namespace divesim::scenario::sections
