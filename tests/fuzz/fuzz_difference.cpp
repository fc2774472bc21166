// Which member two scenarios or vehicles differ in: names the field a writer dropped or changed.
#include <vector>

#include "fuzz/fuzz_checks.hpp"

namespace divesim::fuzz {
namespace {

// Members compared in order; the first unequal one is named.
class Differ {
 public:
  template <typename T>
  Differ& member(const char* name, const T& a, const T& b) {
    if (first_.empty() && !(a == b)) first_ = name;
    return *this;
  }
  std::string first() const { return first_; }

 private:
  std::string first_;
};

}  // namespace

std::string vehicle_difference(const scenario::VehicleDescription& a, const scenario::VehicleDescription& b) {
  if (a == b) return {};
  const model::VehicleParams &p = a.params, &q = b.params;
  Differ d;
  d.member("model", a.model, b.model)
      .member("params.name", p.name, q.name)
      .member("params.source", p.source, q.source)
      .member("params.linear_set", p.linear_set, q.linear_set)
      .member("params.mass", p.mass, q.mass)
      .member("params.inertia", p.inertia, q.inertia)
      .member("params.r_G", p.r_G, q.r_G)
      .member("params.r_B", p.r_B, q.r_B)
      .member("params.gravity", p.gravity, q.gravity)
      .member("params.delta_weight", p.delta_weight, q.delta_weight)
      .member("params.length", p.length, q.length)
      .member("params.water_density", p.water_density, q.water_density)
      .member("params.coriolis_form", p.coriolis_form, q.coriolis_form)
      .member("params.hydro", p.hydro, q.hydro)
      .member("params.fins", p.fins, q.fins)
      .member("buildup", a.buildup.has_value(), b.buildup.has_value());
  if (d.first().empty() && a.buildup && b.buildup) {
    const model::ComponentBuildupParams &x = *a.buildup, &y = *b.buildup;
    d.member("buildup.name", x.name, y.name)
        .member("buildup.hull", std::vector{x.length, x.diameter, x.spheroid_scale, x.planform_fraction},
                std::vector{y.length, y.diameter, y.spheroid_scale, y.planform_fraction})
        .member("buildup.r_G", x.r_G, y.r_G)
        .member("buildup.r_B", x.r_B, y.r_B)
        .member(
            "buildup.water",
            std::vector{x.rho, x.rho_rigid_body, x.rho_added_mass, x.rho_cross_flow, x.kinematic_viscosity},
            std::vector{y.rho, y.rho_rigid_body, y.rho_added_mass, y.rho_cross_flow, y.kinematic_viscosity})
        .member("buildup.hull_drag_coefficient", x.hull_drag_coefficient, y.hull_drag_coefficient)
        .member("buildup.oswald_efficiency", x.oswald_efficiency, y.oswald_efficiency)
        .member("buildup.cross_flow_strips", x.cross_flow_strips, y.cross_flow_strips)
        .member("buildup.roll_added_inertia_ratio", x.roll_added_inertia_ratio, y.roll_added_inertia_ratio)
        .member("buildup.drop_pitch_yaw_munk", x.drop_pitch_yaw_munk, y.drop_pitch_yaw_munk)
        .member("buildup.damping",
                std::vector{x.surge_time_constant, x.sway_time_constant, x.yaw_time_constant,
                            x.roll_damping_ratio, x.pitch_damping_ratio, x.surge_fade_rate},
                std::vector{y.surge_time_constant, y.sway_time_constant, y.yaw_time_constant,
                            y.roll_damping_ratio, y.pitch_damping_ratio, y.surge_fade_rate})
        .member("buildup.surge_fade_speed_as_mss", x.surge_fade_speed_as_mss, y.surge_fade_speed_as_mss)
        .member("buildup.gravity", x.gravity, y.gravity)
        .member("buildup.delta_weight", x.delta_weight, y.delta_weight)
        .member("buildup.propeller", x.propeller, y.propeller)
        .member("buildup.rudder", x.rudder, y.rudder)
        .member("buildup.stern", x.stern, y.stern)
        .member("buildup.max_fin_angle", x.max_fin_angle, y.max_fin_angle);
  }
  d.member("shape", a.shape, b.shape);
  return d.first().empty() ? "buildup (another member)" : d.first();
}

std::string scenario_difference(const scenario::Scenario& a, const scenario::Scenario& b) {
  if (a == b) return {};
  Differ d;
  d.member("name", a.name, b.name)
      .member("description", a.description, b.description)
      .member("source", a.source, b.source)
      .member("duration", a.duration, b.duration)
      .member("seed", a.seed, b.seed)
      .member("vehicle.file", a.vehicle.file, b.vehicle.file)
      .member("vehicle.overrides", a.vehicle.overrides, b.vehicle.overrides)
      .member("vehicle.model", a.vehicle.model, b.vehicle.model);
  if (d.first().empty()) {
    const std::string v =
        vehicle_difference({a.vehicle.model, a.vehicle.params, a.vehicle.buildup, a.vehicle.shape},
                           {b.vehicle.model, b.vehicle.params, b.vehicle.buildup, b.vehicle.shape});
    if (!v.empty()) return "vehicle." + v;
  }
  d.member("physics", a.physics, b.physics)
      .member("initial", a.initial, b.initial)
      .member("actuators.limits", a.actuators.limits, b.actuators.limits)
      .member("actuators", a.actuators, b.actuators)
      .member("schedule", a.schedule, b.schedule)
      .member("control", a.control, b.control)
      .member("reference", a.reference, b.reference)
      .member("environment.params", a.environment.params, b.environment.params)
      .member("environment", a.environment, b.environment)
      .member("sensors", a.sensors, b.sensors)
      .member("uncertainty.plant_nominal", a.uncertainty.plant_nominal, b.uncertainty.plant_nominal)
      .member("uncertainty", a.uncertainty, b.uncertainty)
      .member("control_ticks", a.control_ticks, b.control_ticks);
  return d.first().empty() ? "a member not listed in scenario_difference" : d.first();
}

}  // namespace divesim::fuzz
