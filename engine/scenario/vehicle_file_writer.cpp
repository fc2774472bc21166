// vehicle_to_toml: a vehicle description written back in the keys and units load_vehicle_file reads
// (docs/vehicle-format.md), so that reading the text gives back the same VehicleDescription.
#include <string>

#include "common/number_format.hpp"
#include "scenario/toml_writer.hpp"
#include "scenario/vehicle_file.hpp"

namespace divesim::scenario {
namespace {

void write_coefficients(const model::VehicleParams& p, TomlWriter& out) {
  out.table("vehicle");
  out.string("name", p.name);
  out.string("model", kCoefficientsFamily);
  out.number("length_m", p.length);
  out.number("water_density_kg_m3", p.water_density);
  out.string("linear_set", p.linear_set);
  out.string("coriolis_form",
             p.coriolis_form == model::CoriolisForm::FullAddedMass ? "full_added_mass" : "totals");

  out.table("mass");
  out.number("mass_kg", p.mass);
  out.vec3("inertia_kg_m2", p.inertia);
  out.vec3("r_G_m", p.r_G);
  out.vec3("r_B_m", p.r_B);

  out.table("hydrostatics");
  out.number("gravity_m_s2", p.gravity);
  out.number("delta_weight_N", p.delta_weight);

  const model::HydroCoefficients& h = p.hydro;
  out.table("added_mass");
  out.number("X_udot", h.X_udot);
  out.number("Y_vdot", h.Y_vdot);
  out.number("Y_rdot", h.Y_rdot);
  out.number("Z_wdot", h.Z_wdot);
  out.number("Z_qdot", h.Z_qdot);
  out.number("K_pdot", h.K_pdot);
  out.number("M_wdot", h.M_wdot);
  out.number("M_qdot", h.M_qdot);
  out.number("N_vdot", h.N_vdot);
  out.number("N_rdot", h.N_rdot);

  out.table("surge");
  out.number("X_uu", h.X_uu);
  out.number("X_ww", h.X_ww);
  out.number("X_vv", h.X_vv);
  out.number("X_qq", h.X_qq);
  out.number("X_rr", h.X_rr);
  out.number("X_wq", h.X_wq);

  out.table("sway_yaw");
  out.number("Y_uv", h.Y_uv);
  out.number("Y_ur", h.Y_ur);
  out.number("N_uv", h.N_uv);
  out.number("N_ur", h.N_ur);
  out.number("Y_vv", h.Y_vv);
  out.number("Y_rr", h.Y_rr);
  out.number("N_vv", h.N_vv);
  out.number("N_rr", h.N_rr);

  out.table("heave_pitch");
  out.number("Z_ww", h.Z_ww);
  out.number("M_qq", h.M_qq);
  // Only the set in use: the description holds no other (the file's other set is read, checked, dropped).
  out.table("heave_pitch.set_" + p.linear_set);
  out.number("Z_uw", h.Z_uw);
  out.number("Z_uq", h.Z_uq);
  out.number("M_uw", h.M_uw);
  out.number("M_uq", h.M_uq);

  out.table("roll");
  out.number("K_p", h.K_p);
  out.number("K_pp", h.K_pp);

  out.table("fins");
  out.number("Z_ds", h.Z_ds);
  out.number("M_ds", h.M_ds);
  out.number("Y_dr", h.Y_dr);
  out.number("N_dr", h.N_dr);
  out.number("X_dsds", h.X_dsds);
  out.number("X_drdr", h.X_drdr);
  out.number("X_wds", h.X_wds);
  out.number("X_qds", h.X_qds);
  out.raw("stall_angle_deg", common::format_degrees_exact(p.fins.stall_angle));
}

void write_surface(const model::ControlSurfaceParams& c, const char* table, TomlWriter& out) {
  out.table(table);
  out.number("area_m2", c.area);
  out.number("lift_slope_per_rad", c.lift_slope);
  out.number("x_m", c.x);
}

// Gravity is written as gravity_m_s2 whether the file gave it or latitude_deg (the same g either way).
void write_buildup(const model::ComponentBuildupParams& p, TomlWriter& out) {
  out.table("vehicle");
  out.string("name", p.name);
  out.string("model", kComponentBuildupFamily);

  out.table("hull");
  out.number("length_m", p.length);
  out.number("diameter_m", p.diameter);
  out.number("spheroid_scale", p.spheroid_scale);
  out.number("planform_fraction", p.planform_fraction);
  out.number("drag_coefficient", p.hull_drag_coefficient);
  out.number("oswald_efficiency", p.oswald_efficiency);
  out.integer("cross_flow_strips", p.cross_flow_strips);

  out.table("mass");
  out.vec3("r_G_m", p.r_G);
  out.vec3("r_B_m", p.r_B);

  out.table("water");
  out.number("density_kg_m3", p.rho);
  out.number("rigid_body_density_kg_m3", p.rho_rigid_body);
  out.number("added_mass_density_kg_m3", p.rho_added_mass);
  out.number("cross_flow_density_kg_m3", p.rho_cross_flow);
  out.number("kinematic_viscosity_m2_s", p.kinematic_viscosity);

  out.table("hydrostatics");
  out.number("gravity_m_s2", p.gravity);
  out.number("delta_weight_N", p.delta_weight);

  out.table("added_mass");
  out.number("roll_inertia_ratio", p.roll_added_inertia_ratio);
  out.boolean("drop_pitch_yaw_munk", p.drop_pitch_yaw_munk);

  out.table("damping");
  out.number("surge_time_constant_s", p.surge_time_constant);
  out.number("sway_time_constant_s", p.sway_time_constant);
  out.number("yaw_time_constant_s", p.yaw_time_constant);
  out.number("roll_damping_ratio", p.roll_damping_ratio);
  out.number("pitch_damping_ratio", p.pitch_damping_ratio);
  out.number("surge_fade_rate_s_m", p.surge_fade_rate);
  out.boolean("surge_fade_speed_as_mss", p.surge_fade_speed_as_mss);

  const model::PropellerParams& pr = p.propeller;
  out.table("propeller");
  out.number("diameter_m", pr.diameter);
  out.number("thrust_deduction", pr.thrust_deduction);
  out.number("advance_speed_ratio", pr.advance_speed_ratio);
  out.number("kt0", pr.kt0);
  out.number("kq0", pr.kq0);
  out.number("kt_max", pr.kt_max);
  out.number("kq_max", pr.kq_max);
  out.number("j_max", pr.j_max);
  out.number("roll_torque_factor", pr.roll_torque_factor);
  out.number("max_rpm", pr.max_rpm);

  write_surface(p.rudder, "rudder", out);
  write_surface(p.stern, "stern", out);
  out.table("fins");
  out.raw("max_angle_deg", common::format_degrees_exact(p.max_fin_angle));
}

// [shape]: what read_hull_shape reads (the length, diameters and fin chords come from the physics).
void write_shape(const model::HullShape& h, TomlWriter& out) {
  out.table("shape");
  out.string("profile", "myring");
  out.number("nose_length_m", h.nose_length);
  out.number("nose_exponent", h.nose_exponent);
  out.number("nose_offset_m", h.nose_offset);
  out.number("tail_length_m", h.tail_length);
  out.raw("tail_angle_deg", common::format_degrees_exact(h.tail_angle));
  out.number("tail_offset_m", h.tail_offset);
  out.number("fin_x_m", h.fin_x);
  out.number("fin_span_m", h.fin_span);
  out.integer("propeller_blades", h.propeller_blades);
  out.boolean("shroud", h.shroud);
  out.vec3("colour_rgb", model::Vec3(h.colour[0], h.colour[1], h.colour[2]));
}

}  // namespace

std::string vehicle_to_toml(const VehicleDescription& vehicle) {
  TomlWriter out;
  out.comment("Vehicle " + vehicle.params.name + " as divesim read it (" + vehicle.params.source + ").");
  if (vehicle.buildup) {
    write_buildup(*vehicle.buildup, out);
    if (vehicle.shape) write_shape(*vehicle.shape, out);
  } else {
    write_coefficients(vehicle.params, out);
  }
  return out.text();
}

}  // namespace divesim::scenario
