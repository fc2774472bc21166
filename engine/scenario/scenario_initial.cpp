// [initial] section of a scenario: the state at t = 0 (degrees in the file, radians inside).
#include <cmath>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_sections.hpp"

namespace divesim::scenario::sections {
namespace {

model::Vec3 deg_to_rad3(const model::Vec3& d) {
  return {common::deg_to_rad(d.x()), common::deg_to_rad(d.y()), common::deg_to_rad(d.z())};
}

std::string degrees3(const model::Vec3& r) {
  std::string text = "[";
  text += common::format_degrees_exact(r.x()) + ", " + common::format_degrees_exact(r.y()) + ", " +
          common::format_degrees_exact(r.z()) + "]";
  return text;
}

}  // namespace

InitialState parse_initial(TableReader s) {
  InitialState init;
  model::RigidState& x = init.state;
  // Depth is positive down (NED); above the surface the model means nothing.
  const model::Vec3 position = s.vec3_or("position_m", model::Vec3::Zero(), Range::closed(-1e6, 1e6), "m");
  if (position.z() < 0)
    s.error("position_m", "expected a depth (third element) >= 0 m (NED, z down), got " +
                              common::format_number(position.z()));
  // Roll and yaw anywhere; pitch short of the zyx Euler singularity at +-90 degrees.
  const model::Vec3 attitude =
      s.vec3_or("attitude_deg", model::Vec3::Zero(), Range::closed(-180, 180), "deg");
  if (std::abs(attitude.y()) >= 85) {
    s.error("attitude_deg",
            "expected a pitch (second element) in (-85, 85) deg (Euler angles are singular at +-90), got " +
                common::format_number(attitude.y()));
  }
  const model::Vec3 velocity = s.vec3_or("velocity_m_s", model::Vec3::Zero(), Range::closed(-10, 10), "m/s");
  const model::Vec3 rates = s.vec3_or("rates_deg_s", model::Vec3::Zero(), Range::closed(-360, 360), "deg/s");
  x.eta << position, deg_to_rad3(attitude);
  x.nu << velocity, deg_to_rad3(rates);
  return init;
}

void write_initial(const InitialState& init, TomlWriter& out) {
  const model::RigidState& x = init.state;
  out.table("initial");
  out.vec3("position_m", x.eta.head<3>());
  out.raw("attitude_deg", degrees3(x.eta.tail<3>()));
  out.vec3("velocity_m_s", x.nu.head<3>());
  out.raw("rates_deg_s", degrees3(x.nu.tail<3>()));
}

}  // namespace divesim::scenario::sections
