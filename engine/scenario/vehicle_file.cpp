#include "scenario/vehicle_file.hpp"

#include <array>
#include <cmath>
#include <string_view>

#include <Eigen/Eigenvalues>

#include "common/units.hpp"
#include "model/hydrodynamics.hpp"
#include "common/number_format.hpp"
#include "scenario/toml_reader.hpp"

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

// Checks that need several keys at once. Each names the key a user would edit.
void check_physics(model::VehicleParams& p, TableReader mass, TableReader hydrostatics, TableReader added_mass,
                   const VehicleOverrides& overrides) {
  const model::Vec3 I = p.inertia;
  if (I.x() + I.y() < I.z() || I.y() + I.z() < I.x() || I.z() + I.x() < I.y()) {
    mass.error("inertia_kg_m2", "principal moments of inertia must satisfy the triangle inequality "
                                "(I_x + I_y >= I_z and cyclic) for a real body, got [" +
                                    common::format_number(I.x()) + ", " + common::format_number(I.y()) + ", " +
                                    common::format_number(I.z()) + "]");
  }
  if (std::abs(p.delta_weight) >= p.weight()) {
    hydrostatics.error("delta_weight_N",
                       "W - B must be smaller in magnitude than the weight m g = " + common::format_number(p.weight()) +
                           " N, got " + common::format_number(p.delta_weight) +
                           (overrides.delta_weight ? " (set by the scenario)" : ""));
  }
  // The fluid can never make the body lighter than nothing: M_RB + M_A must be positive definite,
  // or the accelerations of the model are meaningless.
  const model::Hydrodynamics hydro(p);
  const Eigen::SelfAdjointEigenSolver<model::Mat6> eig(0.5 * (hydro.mass_matrix() + hydro.mass_matrix().transpose()));
  const double smallest = eig.eigenvalues().minCoeff();
  if (!(smallest > 0)) {
    added_mass.table_error("table '" + added_mass.path() +
                           "': the mass matrix M_RB + M_A is not positive definite (smallest eigenvalue " +
                           common::format_number(smallest) + "); check the signs of the added-mass derivatives");
  }
}

}  // namespace

model::VehicleParams load_vehicle(const std::filesystem::path& path, const VehicleOverrides& overrides) {
  TomlDocument doc = TomlDocument::parse_file(path);
  TableReader root = doc.root();
  model::VehicleParams p;
  p.source = path.string();

  TableReader vehicle = root.table("vehicle");
  p.name = vehicle.string("name");
  p.length = vehicle.number("length_m", Range::positive(), "m");
  p.water_density = vehicle.number("water_density_kg_m3", Range::positive(), "kg/m^3");
  p.linear_set = vehicle.choice_or("linear_set", model::kLinearSets, "B");
  if (overrides.linear_set) p.linear_set = *overrides.linear_set;
  const std::string form = vehicle.choice_or("coriolis_form", kCoriolisForms, "totals");
  p.coriolis_form = form == "full_added_mass" ? model::CoriolisForm::FullAddedMass : model::CoriolisForm::Totals;

  TableReader mass = root.table("mass");
  p.mass = mass.number("mass_kg", Range::positive(), "kg");
  p.inertia = mass.vec3("inertia_kg_m2", Range::positive(), "kg m^2");
  p.r_G = mass.vec3("r_G_m", Range::any(), "m");
  p.r_B = mass.vec3("r_B_m", Range::any(), "m");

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
  doc.finish();
  return p;
}

}  // namespace divesim::scenario
