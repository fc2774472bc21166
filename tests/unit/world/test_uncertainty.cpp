// Model-uncertainty perturbations: reproducible for a seed, inside their bounds, with the configured
// spread, naming every parameter of VehicleParams, and refusing specs that cannot mean anything.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "model/hydrodynamics.hpp"
#include "model/remus100.hpp"
#include "stats.hpp"
#include "support/infante.hpp"
#include "world/uncertainty.hpp"

namespace divesim::world {
namespace {

using divesim::testing::infante;

// Every number in VehicleParams, listed by hand (independently of uncertainty.cpp's table).
std::vector<double> flatten(const model::VehicleParams& v) {
  const auto& h = v.hydro;
  return {v.mass,    v.inertia.x(),  v.inertia.y(), v.inertia.z(),   v.r_G.x(),
          v.r_G.y(), v.r_G.z(),      v.r_B.x(),     v.r_B.y(),       v.r_B.z(),
          v.gravity, v.delta_weight, v.length,      v.water_density, v.fins.stall_angle,
          h.X_udot,  h.Y_vdot,       h.Y_rdot,      h.Z_wdot,        h.Z_qdot,
          h.K_pdot,  h.M_wdot,       h.M_qdot,      h.N_vdot,        h.N_rdot,
          h.X_uu,    h.X_ww,         h.X_vv,        h.X_qq,          h.X_rr,
          h.X_wq,    h.Y_uv,         h.Y_ur,        h.Y_vv,          h.Y_rr,
          h.N_uv,    h.N_ur,         h.N_vv,        h.N_rr,          h.Z_uw,
          h.Z_uq,    h.Z_ww,         h.M_uw,        h.M_uq,          h.M_qq,
          h.K_p,     h.K_pp,         h.Z_ds,        h.M_ds,          h.Y_dr,
          h.N_dr,    h.X_dsds,       h.X_drdr,      h.X_wds,         h.X_qds};
}

UncertaintySpec monte_carlo_spec() {
  UncertaintySpec s;
  s.perturbations = {
      {"hydro.M_uw", PerturbationMode::Relative, PerturbationDistribution::Uniform, 50.0, 3.0},
      {"hydro.Z_uw", PerturbationMode::Relative, PerturbationDistribution::Normal, 20.0, 2.0},
      {"mass", PerturbationMode::Absolute, PerturbationDistribution::Normal, 10.0, 3.0},
      {"delta_weight", PerturbationMode::Absolute, PerturbationDistribution::Uniform, 30.0, 3.0},
      {"r_B.z", PerturbationMode::Absolute, PerturbationDistribution::Uniform, 0.005, 3.0},
  };
  return s;
}

TEST(Uncertainty, ReproducibleForASeedAndNominalUntouched) {
  const model::VehicleParams nominal = infante();
  Rng a(31), b(31), c(32);
  const model::VehicleParams pa = perturb(nominal, monte_carlo_spec(), a);
  const model::VehicleParams pb = perturb(nominal, monte_carlo_spec(), b);
  const model::VehicleParams pc = perturb(nominal, monte_carlo_spec(), c);
  EXPECT_EQ(flatten(pa), flatten(pb));
  EXPECT_NE(flatten(pa), flatten(pc));
  EXPECT_EQ(flatten(nominal), flatten(infante()));
  EXPECT_NE(pa.hydro.M_uw, nominal.hydro.M_uw);
  EXPECT_EQ(pa.hydro.M_uq, nominal.hydro.M_uq);  // not in the spec
}

TEST(Uncertainty, DrawsRespectTheirBoundsAndSpread) {
  const model::VehicleParams nominal = infante();
  Rng rng(5);
  std::vector<double> m_uw, z_uw, mass, dw, zb;
  for (int i = 0; i < 20000; ++i) {
    std::vector<AppliedPerturbation> applied;
    const model::VehicleParams p = perturb(nominal, monte_carlo_spec(), rng, &applied);
    ASSERT_EQ(applied.size(), 5U);
    EXPECT_EQ(applied[0].perturbed, p.hydro.M_uw);
    m_uw.push_back(p.hydro.M_uw / nominal.hydro.M_uw - 1.0);
    z_uw.push_back(p.hydro.Z_uw / nominal.hydro.Z_uw - 1.0);
    mass.push_back(p.mass - nominal.mass);
    dw.push_back(p.delta_weight);
    zb.push_back(p.r_B.z() - nominal.r_B.z());
  }
  auto within = [](const std::vector<double>& x, double bound) {
    return std::all_of(x.begin(), x.end(), [&](double v) { return std::abs(v) <= bound; });
  };
  EXPECT_TRUE(within(m_uw, 0.5));
  EXPECT_TRUE(within(z_uw, 2.0 * 0.2));  // normal, clipped at 2 sigma
  EXPECT_TRUE(within(mass, 3.0 * 10.0));
  EXPECT_TRUE(within(dw, 30.0));
  EXPECT_TRUE(within(zb, 0.005));
  // The uniform draws fill their interval: min and max within 1 % of its ends.
  EXPECT_GT(*std::max_element(m_uw.begin(), m_uw.end()), 0.495);
  EXPECT_LT(*std::min_element(m_uw.begin(), m_uw.end()), -0.495);
  const double n = 20000.0;
  // Uniform on (-w, w): sd w / sqrt(3). Normal clipped at c sigma: sd sigma sqrt(1 - 2 c phi(c) / (2 Phi(c) -
  // 1)).
  EXPECT_NEAR(std::sqrt(testing::variance_of(m_uw)), 0.5 / std::sqrt(3.0),
              5.0 * 0.5 / std::sqrt(3.0) * std::sqrt(0.8 / (2.0 * n)));
  const auto clipped_sd = [](double c) {
    const double phi = std::exp(-0.5 * c * c) / std::sqrt(2.0 * 3.141592653589793);
    return std::sqrt(1.0 - 2.0 * c * phi / std::erf(c / std::sqrt(2.0)));
  };
  EXPECT_NEAR(std::sqrt(testing::variance_of(z_uw)), 0.2 * clipped_sd(2.0), 5.0 * 0.2 / std::sqrt(2.0 * n));
  EXPECT_NEAR(std::sqrt(testing::variance_of(mass)), 10.0 * clipped_sd(3.0), 5.0 * 10.0 / std::sqrt(2.0 * n));
  EXPECT_NEAR(testing::mean_of(mass), 0.0, 5.0 * 10.0 / std::sqrt(n));
  EXPECT_NEAR(testing::mean_of(dw), 0.0, 5.0 * 30.0 / std::sqrt(3.0 * n));
}

TEST(Uncertainty, EveryNamedParameterChangesExactlyItsField) {
  const model::VehicleParams nominal = infante();
  const std::vector<double> base = flatten(nominal);
  const std::vector<std::string> names = parameter_names();
  EXPECT_EQ(names.size(), base.size() - 1);  // every number but gravity, which is not uncertain
  for (const std::string& name : names) {
    UncertaintySpec s;
    s.perturbations = {{name, PerturbationMode::Absolute, PerturbationDistribution::Uniform, 1e-3, 3.0}};
    Rng rng(1);
    const std::vector<double> p = flatten(perturb(nominal, s, rng));
    int changed = 0;
    for (std::size_t i = 0; i < p.size(); ++i) changed += p[i] != base[i];
    const bool linked = !linked_parameter(name).empty();
    EXPECT_EQ(changed, linked ? 2 : 1) << name;
  }
}

TEST(Uncertainty, EachAddedMassCrossPairStaysOneValue) {
  EXPECT_EQ(linked_parameter("hydro.Z_qdot"), "hydro.M_wdot");
  EXPECT_EQ(linked_parameter("hydro.M_wdot"), "hydro.Z_qdot");
  EXPECT_EQ(linked_parameter("hydro.Y_rdot"), "hydro.N_vdot");
  EXPECT_EQ(linked_parameter("hydro.N_vdot"), "hydro.Y_rdot");
  EXPECT_EQ(linked_parameter("hydro.M_uw"), "");
  const model::VehicleParams nominal = infante();
  for (const std::string name : {"hydro.M_wdot", "hydro.Z_qdot", "hydro.N_vdot", "hydro.Y_rdot"}) {
    UncertaintySpec s;
    s.perturbations = {{name, PerturbationMode::Relative, PerturbationDistribution::Uniform, 30.0, 3.0}};
    Rng rng(2);
    const model::VehicleParams p = perturb(nominal, s, rng);
    EXPECT_EQ(p.hydro.Z_qdot, p.hydro.M_wdot) << name;
    EXPECT_EQ(p.hydro.Y_rdot, p.hydro.N_vdot) << name;
    EXPECT_NO_THROW(model::Hydrodynamics{p}) << name;
    const bool heave = name == "hydro.M_wdot" || name == "hydro.Z_qdot";
    EXPECT_NE(heave ? p.hydro.Z_qdot : p.hydro.Y_rdot, heave ? nominal.hydro.Z_qdot : nominal.hydro.Y_rdot)
        << name;
    s.perturbations.push_back({std::string(linked_parameter(name)), PerturbationMode::Relative,
                               PerturbationDistribution::Uniform, 30.0, 3.0});
    EXPECT_THROW(perturb(nominal, s, rng), std::invalid_argument) << name << " and its pair";
  }
}

// One uniform perturbation.
UncertaintySpec one(std::string name, PerturbationMode mode, double amount) {
  UncertaintySpec s;
  s.perturbations = {{std::move(name), mode, PerturbationDistribution::Uniform, amount, 3.0}};
  return s;
}

TEST(Uncertainty, RejectsSpecsThatCannotMeanAnything) {
  const model::VehicleParams nominal = infante();
  Rng rng(3);
  try {
    perturb(nominal, one("hydro.M_uww", PerturbationMode::Relative, 10.0), rng);
    FAIL() << "unknown name accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "uncertainty: unknown parameter 'hydro.M_uww'; did you mean 'hydro.M_uw'?");
  }
  // X_qq is 0 (model.md §1.3): a relative perturbation would silently do nothing.
  EXPECT_THROW(perturb(nominal, one("hydro.X_qq", PerturbationMode::Relative, 10.0), rng),
               std::invalid_argument);
  EXPECT_NO_THROW(perturb(nominal, one("hydro.X_qq", PerturbationMode::Absolute, 500.0), rng));
  EXPECT_THROW(perturb(nominal, one("mass", PerturbationMode::Relative, -5.0), rng), std::invalid_argument);
  UncertaintySpec twice = one("mass", PerturbationMode::Relative, 5.0);
  twice.perturbations.push_back(twice.perturbations.front());
  EXPECT_THROW(perturb(nominal, twice, rng), std::invalid_argument);
  // +-150 % of the mass draws a non-positive mass one time in six: refused, not returned.
  int refused = 0;
  for (int i = 0; i < 30; ++i) {
    try {
      perturb(nominal, one("mass", PerturbationMode::Relative, 150.0), rng);
    } catch (const std::invalid_argument&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_LT(refused, 30);
}

// Every number in ComponentBuildupParams, listed by hand (independently of uncertainty.cpp's table),
// with the name the table gives it ("" for those it does not perturb).
std::vector<std::pair<std::string, double>> flatten(const model::ComponentBuildupParams& b) {
  const auto& p = b.propeller;
  return {{"hull.length", b.length},
          {"hull.diameter", b.diameter},
          {"hull.spheroid_scale", b.spheroid_scale},
          {"hull.planform_fraction", b.planform_fraction},
          {"r_G.x", b.r_G.x()},
          {"r_G.y", b.r_G.y()},
          {"r_G.z", b.r_G.z()},
          {"r_B.x", b.r_B.x()},
          {"r_B.y", b.r_B.y()},
          {"r_B.z", b.r_B.z()},
          {"water_density", b.rho},
          {"", b.rho_rigid_body},
          {"", b.rho_added_mass},
          {"", b.rho_cross_flow},
          {"", b.kinematic_viscosity},
          {"", b.gravity},
          {"delta_weight", b.delta_weight},
          {"added_mass.roll_inertia_ratio", b.roll_added_inertia_ratio},
          {"", b.drop_pitch_yaw_munk ? 1.0 : 0.0},
          {"hull.drag_coefficient", b.hull_drag_coefficient},
          {"hull.oswald_efficiency", b.oswald_efficiency},
          {"", static_cast<double>(b.cross_flow_strips)},
          {"damping.surge_time_constant", b.surge_time_constant},
          {"damping.sway_time_constant", b.sway_time_constant},
          {"damping.yaw_time_constant", b.yaw_time_constant},
          {"damping.roll_damping_ratio", b.roll_damping_ratio},
          {"damping.pitch_damping_ratio", b.pitch_damping_ratio},
          {"damping.surge_fade_rate", b.surge_fade_rate},
          {"", b.surge_fade_speed_as_mss ? 1.0 : 0.0},
          {"", p.diameter},
          {"propeller.thrust_deduction", p.thrust_deduction},
          {"propeller.advance_speed_ratio", p.advance_speed_ratio},
          {"propeller.kt0", p.kt0},
          {"propeller.kq0", p.kq0},
          {"propeller.kt_max", p.kt_max},
          {"propeller.kq_max", p.kq_max},
          {"", p.j_max},
          {"", p.roll_torque_factor},
          {"", p.max_rpm},
          {"rudder.area", b.rudder.area},
          {"rudder.lift_slope", b.rudder.lift_slope},
          {"rudder.x", b.rudder.x},
          {"stern.area", b.stern.area},
          {"stern.lift_slope", b.stern.lift_slope},
          {"stern.x", b.stern.x},
          {"", b.max_fin_angle}};
}

// A seeded draw on a build-up coefficient changes that entry, within its bounds, and nothing else;
// the same seed draws the same value; every name the table lists is one field.
TEST(BuildupUncertainty, ASeededDrawChangesTheNamedCoefficientAndOnlyIt) {
  const model::ComponentBuildupParams nominal = model::remus100_params();
  const auto before = flatten(nominal);
  std::size_t named = 0;
  for (const auto& [name, value] : before) named += !name.empty();
  EXPECT_EQ(buildup_parameter_names().size(), named) << "the table and the hand-made list agree";
  for (const std::string& name : buildup_parameter_names()) {
    UncertaintySpec spec;
    spec.perturbations = {{name, PerturbationMode::Absolute, PerturbationDistribution::Uniform, 0.01, 3.0}};
    Rng rng(42);
    std::vector<AppliedPerturbation> applied;
    const auto after = flatten(perturb(nominal, spec, rng, &applied));
    ASSERT_EQ(applied.size(), 1U);
    EXPECT_EQ(applied[0].parameter, name);
    for (std::size_t i = 0; i < before.size(); ++i) {
      if (before[i].first == name) {
        EXPECT_NE(after[i].second, before[i].second) << name;
        EXPECT_LE(std::abs(after[i].second - before[i].second), 0.01) << name;
        EXPECT_EQ(after[i].second, applied[0].perturbed) << name;
        EXPECT_EQ(before[i].second, applied[0].nominal) << name;
      } else {
        EXPECT_EQ(after[i].second, before[i].second)
            << name << " changed entry " << i << " (" << before[i].first << ")";
      }
    }
  }
  // Relative, seeded: the stern planes' lift slope within +-20 %, the same for the same seed.
  UncertaintySpec lift;
  lift.perturbations = {
      {"stern.lift_slope", PerturbationMode::Relative, PerturbationDistribution::Uniform, 20.0, 3.0}};
  Rng a(7), b(7), c(8);
  const double first = perturb(nominal, lift, a).stern.lift_slope;
  EXPECT_EQ(perturb(nominal, lift, b).stern.lift_slope, first);
  EXPECT_NE(perturb(nominal, lift, c).stern.lift_slope, first);
  EXPECT_LE(std::abs(first / nominal.stern.lift_slope - 1.0), 0.2);
  EXPECT_NE(first, nominal.stern.lift_slope);
}

TEST(BuildupUncertainty, RefusesWhatCannotMeanAnything) {
  const model::ComponentBuildupParams nominal = model::remus100_params();
  Rng rng(1);
  try {
    perturb(nominal, one("hydro.M_uw", PerturbationMode::Relative, 10.0), rng);
    FAIL() << "a coefficient-table name accepted for a build-up vehicle";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'hydro.M_uw'"), std::string::npos);
  }
  // r_B.z is 0 in remus100.m: a relative perturbation would do nothing.
  EXPECT_THROW(perturb(nominal, one("r_B.z", PerturbationMode::Relative, 10.0), rng), std::invalid_argument);
  EXPECT_NO_THROW(perturb(nominal, one("r_B.z", PerturbationMode::Absolute, 0.005), rng));
}

}  // namespace
}  // namespace divesim::world
