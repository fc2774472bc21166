#include "scenario/vehicle_file.hpp"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <string_view>

#include "common/input_error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "model/component_buildup.hpp"
#include "model/hydrodynamics.hpp"
#include "model/remus100.hpp"
#include "scenario/toml_reader.hpp"
#include "scenario/vehicle_shape.hpp"

namespace divesim::scenario {
namespace {

constexpr std::array<std::string_view, 2> kCoriolisForms = {"totals", "full_added_mass"};

// Added-mass derivatives on the diagonal are negative in SNAME notation (the water adds inertia);
// quadratic drag and roll damping coefficients are negative (they take energy out).
const Range kNonPositive = Range::non_positive();

struct LinearSet {
  double Z_uw = 0, Z_uq = 0, M_uw = 0, M_uq = 0;
};

LinearSet read_linear_set(TableReader t) {
  LinearSet s;
  s.Z_uw = t.number("Z_uw", Range::any(), "kg/m");
  s.Z_uq = t.number("Z_uq", Range::any(), "kg");
  s.M_uw = t.number("M_uw", Range::any(), "kg");
  s.M_uq = t.number("M_uq", Range::any(), "kg m");
  return s;
}

void read_added_mass(TableReader t, model::HydroCoefficients& h) {
  h.X_udot = t.number("X_udot", kNonPositive, "kg");
  h.Y_vdot = t.number("Y_vdot", kNonPositive, "kg");
  h.Y_rdot = t.number("Y_rdot", Range::any(), "kg m");
  h.Z_wdot = t.number("Z_wdot", kNonPositive, "kg");
  h.Z_qdot = t.number("Z_qdot", Range::any(), "kg m");
  h.K_pdot = t.number("K_pdot", kNonPositive, "kg m^2");
  h.M_wdot = t.number("M_wdot", Range::any(), "kg m");
  h.M_qdot = t.number("M_qdot", kNonPositive, "kg m^2");
  h.N_vdot = t.number("N_vdot", Range::any(), "kg m");
  h.N_rdot = t.number("N_rdot", kNonPositive, "kg m^2");
}

void read_surge(TableReader t, model::HydroCoefficients& h) {
  h.X_uu = t.number("X_uu", kNonPositive, "kg/m");
  h.X_ww = t.number("X_ww", Range::any(), "kg/m");
  h.X_vv = t.number("X_vv", Range::any(), "kg/m");
  h.X_qq = t.number("X_qq", Range::any(), "kg m");
  h.X_rr = t.number("X_rr", Range::any(), "kg m");
  h.X_wq = t.number("X_wq", Range::any(), "kg");
}

void read_sway_yaw(TableReader t, model::HydroCoefficients& h) {
  h.Y_uv = t.number("Y_uv", Range::any(), "kg/m");
  h.Y_ur = t.number("Y_ur", Range::any(), "kg");
  h.N_uv = t.number("N_uv", Range::any(), "kg");
  h.N_ur = t.number("N_ur", Range::any(), "kg m");
  h.Y_vv = t.number("Y_vv", kNonPositive, "kg/m");
  h.Y_rr = t.number("Y_rr", Range::any(), "kg m");
  h.N_vv = t.number("N_vv", Range::any(), "kg");
  h.N_rr = t.number("N_rr", kNonPositive, "kg m^2");
}

void read_fins(TableReader t, model::VehicleParams& p) {
  auto& h = p.hydro;
  h.Z_ds = t.number("Z_ds", Range::any(), "kg/m");
  h.M_ds = t.number("M_ds", Range::any(), "kg");
  h.Y_dr = t.number("Y_dr", Range::any(), "kg/m");
  h.N_dr = t.number("N_dr", Range::any(), "kg");
  h.X_dsds = t.number("X_dsds", kNonPositive, "kg/m");
  h.X_drdr = t.number("X_drdr", kNonPositive, "kg/m");
  h.X_wds = t.number("X_wds", Range::any(), "kg/m");
  h.X_qds = t.number("X_qds", Range::any(), "kg");
  p.fins.stall_angle = common::deg_to_rad(t.number("stall_angle_deg", Range::open_closed(0, 90), "deg"));
}

// CG and CB lie within one vehicle length of the body origin (each component): a point further out
// is a typing slip, and it would make m r^2 swamp the inertia about the CG in M_RB's rounding.
model::Vec3 read_point_on_board(TableReader mass, std::string_view key, double length) {
  const Range range = std::isfinite(length) && length > 0 ? Range::closed(-length, length) : Range::any();
  return mass.vec3(key, range, "m (within one vehicle length of the body origin)");
}

// Checks that need several keys at once. Each names the key a user would edit.
void check_physics(model::VehicleParams& p, TableReader mass, TableReader hydrostatics,
                   TableReader added_mass, const VehicleOverrides& overrides) {
  const model::Vec3 I = p.inertia;
  if (I.x() + I.y() < I.z() || I.y() + I.z() < I.x() || I.z() + I.x() < I.y()) {
    mass.error("inertia_kg_m2",
               "principal moments of inertia must satisfy the triangle inequality "
               "(I_x + I_y >= I_z and cyclic) for a real body, got [" +
                   common::format_number(I.x()) + ", " + common::format_number(I.y()) + ", " +
                   common::format_number(I.z()) + "]");
  }
  if (std::abs(p.delta_weight) >= p.weight()) {
    hydrostatics.error("delta_weight_N", "W - B must be smaller in magnitude than the weight m g = " +
                                             common::format_number(p.weight()) + " N, got " +
                                             common::format_number(p.delta_weight) +
                                             (overrides.delta_weight ? " (set by the scenario)" : ""));
  }
  // An ideal fluid's added-mass matrix is symmetric (docs/model.md §1.3): each cross pair is one
  // value, written under both names. A file that gives two is refused rather than silently changed.
  bool symmetric = true;
  const auto one_value = [&](const char* first, double a, const char* second, double b) {
    if (a == b) return;
    symmetric = false;
    added_mass.error(
        second, std::string("expected the value of ") + first + ", " + common::format_number(a) + ", got " +
                    common::format_number(b) +
                    ": the added-mass matrix of an ideal fluid is symmetric (docs/model.md §1.3); "
                    "write one value under both names, e.g. their mean " +
                    common::format_number(0.5 * (a + b)));
  };
  one_value("Y_rdot", p.hydro.Y_rdot, "N_vdot", p.hydro.N_vdot);
  one_value("Z_qdot", p.hydro.Z_qdot, "M_wdot", p.hydro.M_wdot);
  if (!symmetric) return;
  // The fluid can never make the body lighter than nothing: M_RB + M_A must be positive definite,
  // or the accelerations of the model are meaningless.
  const model::Hydrodynamics hydro(p);
  const Eigen::SelfAdjointEigenSolver<model::Mat6> eig(
      0.5 * (hydro.mass_matrix() + hydro.mass_matrix().transpose()));
  const double smallest = eig.eigenvalues().minCoeff();
  if (!(smallest > 0)) {
    added_mass.table_error("table '" + added_mass.path() +
                           "': the mass matrix M_RB + M_A is not positive definite (smallest eigenvalue " +
                           common::format_number(smallest) +
                           "); check the signs of the added-mass derivatives");
  }
}

// The coefficient family (infante.toml): every key of model::VehicleParams.
model::VehicleParams read_coefficients(TomlDocument& doc, TableReader vehicle,
                                       const std::filesystem::path& path, const VehicleOverrides& overrides) {
  TableReader root = doc.root();
  model::VehicleParams p;
  p.source = path.string();
  p.name = vehicle.string("name");
  p.length = vehicle.number("length_m", Range::positive(), "m");
  p.water_density = vehicle.number("water_density_kg_m3", Range::positive(), "kg/m^3");
  p.linear_set = vehicle.choice_or("linear_set", model::kLinearSets, "B");
  if (overrides.linear_set) p.linear_set = *overrides.linear_set;
  const std::string form = vehicle.choice_or("coriolis_form", kCoriolisForms, "totals");
  p.coriolis_form =
      form == "full_added_mass" ? model::CoriolisForm::FullAddedMass : model::CoriolisForm::Totals;

  TableReader mass = root.table("mass");
  p.mass = mass.number("mass_kg", Range::positive(), "kg");
  p.inertia = mass.vec3("inertia_kg_m2", Range::positive(), "kg m^2");
  p.r_G = read_point_on_board(mass, "r_G_m", p.length);
  p.r_B = read_point_on_board(mass, "r_B_m", p.length);

  TableReader hydrostatics = root.table("hydrostatics");
  p.gravity = hydrostatics.number("gravity_m_s2", Range::positive(), "m/s^2");
  p.delta_weight = hydrostatics.number("delta_weight_N", Range::any(), "N");
  if (overrides.gravity) p.gravity = *overrides.gravity;
  if (overrides.delta_weight) p.delta_weight = *overrides.delta_weight;

  TableReader added_mass = root.table("added_mass");
  read_added_mass(added_mass, p.hydro);
  read_surge(root.table("surge"), p.hydro);
  read_sway_yaw(root.table("sway_yaw"), p.hydro);

  TableReader heave_pitch = root.table("heave_pitch");
  p.hydro.Z_ww = heave_pitch.number("Z_ww", kNonPositive, "kg/m");
  p.hydro.M_qq = heave_pitch.number("M_qq", kNonPositive, "kg m^2");
  // Both estimates are read (and so checked), whichever one is used.
  std::array<std::optional<LinearSet>, 2> sets;
  for (std::size_t i = 0; i < model::kLinearSets.size(); ++i) {
    const std::string key = "set_" + std::string(model::kLinearSets[i]);
    if (heave_pitch.has(key)) sets[i] = read_linear_set(heave_pitch.section(key));
  }
  const std::size_t chosen = p.linear_set == "A" ? 0 : 1;
  if (!sets[chosen]) {
    heave_pitch.error("set_" + p.linear_set, "required table is missing: linear_set = \"" + p.linear_set +
                                                 "\" selects it" +
                                                 (overrides.linear_set ? " (set by the scenario)" : ""));
  } else {
    p.hydro.Z_uw = sets[chosen]->Z_uw;
    p.hydro.Z_uq = sets[chosen]->Z_uq;
    p.hydro.M_uw = sets[chosen]->M_uw;
    p.hydro.M_uq = sets[chosen]->M_uq;
  }

  TableReader roll = root.table("roll");
  p.hydro.K_p = roll.number("K_p", kNonPositive, "N m s/rad");
  p.hydro.K_pp = roll.number("K_pp", kNonPositive, "N m s^2/rad^2");

  read_fins(root.table("fins"), p);

  // Combinations are only meaningful once every single value is valid.
  if (doc.diagnostics().empty()) check_physics(p, mass, hydrostatics, added_mass, overrides);
  return p;
}

model::ControlSurfaceParams read_surface(TableReader t) {
  model::ControlSurfaceParams c;
  c.area = t.number("area_m2", Range::positive(), "m^2");
  c.lift_slope = t.number("lift_slope_per_rad", Range::positive(), "1/rad");
  c.x = t.number("x_m", Range::any(), "m");
  return c;
}

// The component build-up family (remus100.toml): a torpedo-shaped AUV by its geometry
// (model/component_buildup_params.hpp). Fills `stand_in` with what it shares with the coefficient table.
model::ComponentBuildupParams read_buildup(TomlDocument& doc, TableReader vehicle,
                                           const std::filesystem::path& path,
                                           const VehicleOverrides& overrides,
                                           model::VehicleParams& stand_in) {
  TableReader root = doc.root();
  model::ComponentBuildupParams p;
  p.name = vehicle.string("name");

  TableReader hull = root.table("hull");
  p.length = hull.number("length_m", Range::positive(), "m");
  p.diameter = hull.number("diameter_m", Range::positive(), "m");
  p.spheroid_scale = hull.number_or("spheroid_scale", 1.0, Range::open_closed(0, 10), "");
  p.planform_fraction = hull.number("planform_fraction", Range::open_closed(0, 1), "");
  p.hull_drag_coefficient = hull.number("drag_coefficient", Range::non_negative(), "");
  p.oswald_efficiency = hull.number("oswald_efficiency", Range::open_closed(0, 1), "");
  p.cross_flow_strips = static_cast<int>(hull.integer_or("cross_flow_strips", 20, 2, 1000));

  TableReader mass = root.table("mass");
  p.r_G = read_point_on_board(mass, "r_G_m", p.length);
  p.r_B = read_point_on_board(mass, "r_B_m", p.length);

  TableReader water = root.table("water");
  p.rho = water.number("density_kg_m3", Range::positive(), "kg/m^3");
  p.rho_rigid_body = water.number_or("rigid_body_density_kg_m3", p.rho, Range::positive(), "kg/m^3");
  p.rho_added_mass = water.number_or("added_mass_density_kg_m3", p.rho, Range::positive(), "kg/m^3");
  p.rho_cross_flow = water.number_or("cross_flow_density_kg_m3", p.rho, Range::positive(), "kg/m^3");
  p.kinematic_viscosity = water.number_or("kinematic_viscosity_m2_s", 1e-6, Range::positive(), "m^2/s");

  TableReader hydrostatics = root.table("hydrostatics");
  const auto g = hydrostatics.optional_number("gravity_m_s2", Range::positive(), "m/s^2");
  const auto latitude = hydrostatics.optional_number("latitude_deg", Range::closed(-90, 90), "deg");
  if (g && latitude) {
    hydrostatics.error("latitude_deg",
                       "give either gravity_m_s2 or latitude_deg (WGS-84 normal gravity), not both");
  } else if (!g && !latitude && hydrostatics.present()) {
    hydrostatics.table_error(
        "table '" + hydrostatics.path() +
        "': expected gravity_m_s2 [m/s^2] or latitude_deg [deg] (WGS-84 normal gravity)");
  }
  p.gravity = g ? *g : model::wgs84_gravity(common::deg_to_rad(latitude.value_or(0.0)));
  p.delta_weight = hydrostatics.number("delta_weight_N", Range::any(), "N");
  if (overrides.gravity) p.gravity = *overrides.gravity;
  if (overrides.delta_weight) p.delta_weight = *overrides.delta_weight;

  TableReader added_mass = root.table("added_mass");
  p.roll_added_inertia_ratio = added_mass.number("roll_inertia_ratio", Range::closed(0, 10), "");
  p.drop_pitch_yaw_munk = added_mass.boolean_or("drop_pitch_yaw_munk", true);

  TableReader damping = root.table("damping");
  p.surge_time_constant = damping.number("surge_time_constant_s", Range::positive(), "s");
  p.sway_time_constant = damping.number("sway_time_constant_s", Range::positive(), "s");
  p.yaw_time_constant = damping.number("yaw_time_constant_s", Range::positive(), "s");
  p.roll_damping_ratio = damping.number("roll_damping_ratio", Range::closed(0, 10), "");
  p.pitch_damping_ratio = damping.number("pitch_damping_ratio", Range::closed(0, 10), "");
  p.surge_fade_rate = damping.number_or("surge_fade_rate_s_m", 0.0, Range::non_negative(), "s/m");
  p.surge_fade_speed_as_mss = damping.boolean_or("surge_fade_speed_as_mss", false);

  TableReader prop = root.table("propeller");
  auto& pr = p.propeller;
  pr.diameter = prop.number("diameter_m", Range::positive(), "m");
  pr.thrust_deduction = prop.number("thrust_deduction", Range::closed_open(0, 1), "");
  pr.advance_speed_ratio = prop.number("advance_speed_ratio", Range::open_closed(0, 2), "");
  pr.kt0 = prop.number("kt0", Range::non_negative(), "");
  pr.kq0 = prop.number("kq0", Range::non_negative(), "");
  pr.kt_max = prop.number("kt_max", Range::any(), "");
  pr.kq_max = prop.number("kq_max", Range::any(), "");
  pr.j_max = prop.number("j_max", Range::positive(), "");
  pr.roll_torque_factor = prop.number_or("roll_torque_factor", 1.0, Range::closed(0, 1), "");
  pr.max_rpm = prop.number("max_rpm", Range::open_closed(0, 1e5), "rpm");

  p.rudder = read_surface(root.table("rudder"));
  p.stern = read_surface(root.table("stern"));
  TableReader fins = root.table("fins");
  p.max_fin_angle = common::deg_to_rad(fins.number("max_angle_deg", Range::open_closed(0, 90), "deg"));

  stand_in = model::VehicleParams{};
  stand_in.source = path.string();
  stand_in.name = p.name;
  stand_in.length = p.length;
  stand_in.water_density = p.rho;
  stand_in.r_G = p.r_G;
  stand_in.r_B = p.r_B;
  stand_in.gravity = p.gravity;
  stand_in.delta_weight = p.delta_weight;
  stand_in.fins.stall_angle = p.max_fin_angle;
  if (!doc.diagnostics().empty()) return p;
  // The model refuses what it cannot represent (a spheroid that is not prolate, CG not below CB, ...).
  try {
    const model::ComponentBuildup buildup(p);
    stand_in.mass = buildup.body_mass();
    stand_in.inertia = buildup.body_inertia();
    // The strip wave model's added mass of the whole hull (world/hull_strips.hpp): Imlay's, as the
    // model has it.
    stand_in.hydro.X_udot = -buildup.added_mass()(0, 0);
    stand_in.hydro.Y_vdot = -buildup.added_mass()(1, 1);
    stand_in.hydro.Z_wdot = -buildup.added_mass()(2, 2);
    if (std::abs(p.delta_weight) >= buildup.weight()) {
      hydrostatics.error("delta_weight_N", "W - B must be smaller in magnitude than the weight m g = " +
                                               common::format_number(buildup.weight()) + " N, got " +
                                               common::format_number(p.delta_weight) +
                                               (overrides.delta_weight ? " (set by the scenario)" : ""));
    }
  } catch (const std::invalid_argument& e) {
    hull.table_error("table '" + hull.path() + "': " + e.what());
  }
  return p;
}

}  // namespace

VehicleDescription load_vehicle_file(const std::filesystem::path& path, const VehicleOverrides& overrides) {
  TomlDocument doc = TomlDocument::parse_file(path);
  TableReader vehicle = doc.root().table("vehicle");
  VehicleDescription d;
  d.model = vehicle.choice_or("model", kModelFamilies, kCoefficientsFamily);
  // An unknown family: reading the rest as either family would only bury the one real mistake.
  if (!doc.diagnostics().empty()) doc.diagnostics().throw_if_any();
  if (d.model == kComponentBuildupFamily) {
    d.buildup = read_buildup(doc, vehicle, path, overrides, d.params);
    d.shape = read_hull_shape(doc.root().section("shape"), *d.buildup);
  } else {
    d.params = read_coefficients(doc, vehicle, path, overrides);
  }
  doc.finish();
  return d;
}

model::VehicleParams load_vehicle(const std::filesystem::path& path, const VehicleOverrides& overrides) {
  VehicleDescription d = load_vehicle_file(path, overrides);
  if (d.model != kCoefficientsFamily) {
    throw common::InputError(
        {common::location_prefix(path.string(), 0, 0) + "[vehicle] model = \"" + d.model +
         "\": expected a \"coefficients\" vehicle file here (a table of hydrodynamic derivatives)"});
  }
  return std::move(d.params);
}

}  // namespace divesim::scenario
