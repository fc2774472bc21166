#include "scenario/vehicle_shape.hpp"

#include <array>
#include <cmath>
#include <string_view>

#include "common/number_format.hpp"
#include "common/units.hpp"

namespace divesim::scenario {
namespace {

constexpr std::array<std::string_view, 1> kProfiles = {"myring"};

}  // namespace

model::HullShape read_hull_shape(TableReader shape, const model::ComponentBuildupParams& p) {
  model::HullShape h;
  h.length = p.length;
  h.diameter = p.diameter;
  h.propeller_diameter = p.propeller.diameter;
  shape.choice_or("profile", kProfiles, "myring");
  // Defaults: REMUS 100's proportions (assets/vehicles/remus100.toml), without the cut-off ends.
  h.nose_length = shape.number_or("nose_length_m", 0.12 * p.length, Range::positive(), "m");
  h.nose_exponent = shape.number_or("nose_exponent", 2.0, Range::closed(0.5, 10), "");
  h.nose_offset = shape.number_or("nose_offset_m", 0.0, Range::non_negative(), "m");
  h.tail_length = shape.number_or("tail_length_m", 0.34 * p.length, Range::positive(), "m");
  h.tail_angle = common::deg_to_rad(shape.number_or("tail_angle_deg", 25.0, Range::closed(0, 60), "deg"));
  h.tail_offset = shape.number_or("tail_offset_m", 0.0, Range::non_negative(), "m");
  h.fin_x = shape.number_or("fin_x_m", -0.45 * p.length, Range::any(), "m");
  h.fin_span = shape.number_or("fin_span_m", 0.45 * p.diameter, Range::positive(), "m");
  h.propeller_blades = static_cast<int>(shape.integer_or("propeller_blades", 3, 2, 8));
  h.shroud = shape.boolean_or("shroud", false);
  const model::Vec3 c = shape.vec3_or("colour_rgb", {0.95, 0.74, 0.06}, Range::closed(0, 1), "");
  h.colour = {c.x(), c.y(), c.z()};
  h.stern_chord = 0.5 * p.stern.area / h.fin_span;
  h.rudder_chord = 0.5 * p.rudder.area / h.fin_span;

  using common::format_number;
  if (h.nose_offset >= h.nose_length) {
    shape.error("nose_offset_m", "expected less than nose_length_m = " + format_number(h.nose_length) +
                                     " m, got " + format_number(h.nose_offset));
  }
  if (h.tail_offset >= h.tail_length) {
    shape.error("tail_offset_m", "expected less than tail_length_m = " + format_number(h.tail_length) +
                                     " m, got " + format_number(h.tail_offset));
  }
  const double ends = h.nose_length - h.nose_offset + h.tail_length - h.tail_offset;
  if (ends > h.length) {
    shape.error("tail_length_m", "the nose and tail (" + format_number(ends) +
                                     " m without their offsets) are longer than the hull, hull.length_m = " +
                                     format_number(h.length) + " m");
  }
  // The Myring tail stays inside d/2 and closes monotonically only while tan(angle) <= 3 d / (2 c).
  if (std::tan(h.tail_angle) > 1.5 * h.diameter / h.tail_length) {
    shape.error("tail_angle_deg",
                "a Myring tail of length " + format_number(h.tail_length) + " m and diameter " +
                    format_number(h.diameter) + " m bulges past the hull beyond atan(3 d / (2 c)) = " +
                    format_number(common::rad_to_deg(std::atan(1.5 * h.diameter / h.tail_length))) + " deg");
  }
  if (h.fin_x >= 0.5 * h.length || h.fin_x <= -0.5 * h.length) {
    shape.error("fin_x_m", "expected a hinge on the hull, within (-L/2, L/2) = (" +
                               format_number(-0.5 * h.length) + ", " + format_number(0.5 * h.length) +
                               ") m, got " + format_number(h.fin_x));
  }
  return h;
}

}  // namespace divesim::scenario
