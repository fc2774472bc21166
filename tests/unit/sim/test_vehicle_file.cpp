// The vehicle loader: the shipped INFANTE file maps 1:1 onto VehicleParams; overrides; physically
// meaningless vehicles are refused with the reason and the place.
#include <gtest/gtest.h>

#include <regex>

#include "common/input_error.hpp"
#include "common/units.hpp"
#include "fuzz/fuzz_checks.hpp"
#include "scenario/vehicle_file.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

std::filesystem::path infante_path() {
  return common::data_path("assets/vehicles/infante.toml");
}

// The shipped file with the value of one key (the first line "key = ...") replaced.
std::string infante_with(const std::string& key, const std::string& value) {
  const std::string text = testing::read_file(infante_path());
  const std::regex line("(^|\n)" + key + " *= *[^#\n]*");
  EXPECT_TRUE(std::regex_search(text, line)) << key;
  return std::regex_replace(text, line, "$1" + key + " = " + value, std::regex_constants::format_first_only);
}

// Loads text as a vehicle file and returns all messages (empty if it loaded).
std::vector<std::string> errors_of(const std::string& text) {
  testing::TempDir dir;
  testing::write_file(dir / "v.toml", text);
  try {
    scenario::load_vehicle(dir / "v.toml");
  } catch (const common::InputError& e) {
    return e.messages();
  }
  return {};
}

bool any_contains(const std::vector<std::string>& messages, const std::string& part) {
  for (const auto& m : messages) {
    if (m.find(part) != std::string::npos) return true;
  }
  return false;
}

// Both shipped vehicles, one per model family, written with vehicle_to_toml and read back: an
// equal VehicleDescription, member by member (fuzz::vehicle_difference names the first that
// differs). tests/fuzz runs the same round trip on fuzzed vehicle files.
TEST(VehicleFile, ShippedVehiclesWrittenBackReadToEqualDescriptions) {
  for (const char* file : {"infante.toml", "remus100.toml"}) {
    SCOPED_TRACE(file);
    const scenario::VehicleDescription d =
        scenario::load_vehicle_file(common::data_path("assets/vehicles") / file);
    testing::TempDir dir;
    testing::write_file(dir / file, scenario::vehicle_to_toml(d));
    scenario::VehicleDescription again = scenario::load_vehicle_file(dir / file);
    EXPECT_EQ(again.params.source, (dir / file).string());
    again.params.source = d.params.source;  // where each was read from
    EXPECT_EQ(fuzz::vehicle_difference(d, again), "");
    EXPECT_TRUE(d == again);
  }
}

TEST(VehicleFile, ShippedInfanteMapsOntoVehicleParams) {
  const model::VehicleParams p = scenario::load_vehicle(infante_path());
  EXPECT_EQ(p.name, "INFANTE");
  EXPECT_EQ(p.mass, 2234.5);
  EXPECT_EQ(p.inertia, model::Vec3(700, 1700, 2000));
  EXPECT_EQ(p.r_B, model::Vec3(0, 0, -0.041));
  EXPECT_EQ(p.length, 4.215);
  EXPECT_EQ(p.linear_set, "B");
  EXPECT_EQ(p.coriolis_form, model::CoriolisForm::Totals);
  EXPECT_EQ(p.hydro.Z_wdot, -4617.0);
  EXPECT_EQ(p.hydro.Z_qdot, p.hydro.M_wdot);  // symmetrised in the file (model.md §1.3)
  EXPECT_EQ(p.hydro.Z_uw, -6003.0);           // Set B
  EXPECT_EQ(p.hydro.M_uq, -12607.0);
  EXPECT_EQ(p.hydro.M_ds, -791.3);
  EXPECT_EQ(p.hydro.X_qq, 0.0);
  EXPECT_EQ(p.fins.stall_angle, common::deg_to_rad(25.0));
  EXPECT_EQ(p.source, infante_path().string());
}

TEST(VehicleFile, OverridesSelectSetAAndChangeTheHydrostatics) {
  scenario::VehicleOverrides o;
  o.linear_set = "A";
  o.delta_weight = 22.4;
  o.gravity = 9.80;
  const model::VehicleParams p = scenario::load_vehicle(infante_path(), o);
  EXPECT_EQ(p.linear_set, "A");
  EXPECT_EQ(p.hydro.Z_uw, -2745.0);
  EXPECT_EQ(p.hydro.Z_uq, -5399.0);
  EXPECT_EQ(p.hydro.M_uq, -11054.0);
  EXPECT_EQ(p.delta_weight, 22.4);
  EXPECT_EQ(p.gravity, 9.80);
}

TEST(VehicleFile, RefusesNonPositiveMassWithPlaceAndReason) {
  const auto m = errors_of(infante_with("mass_kg", "0.0"));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(std::regex_search(
      m[0], std::regex(R"(^.*v\.toml:[0-9]+:1: key 'mass\.mass_kg': expected a number > 0 kg, got 0$)")))
      << m[0];
}

TEST(VehicleFile, RefusesNegativeInertia) {
  const auto m = errors_of(infante_with("inertia_kg_m2", "[700.0, -1700.0, 2000.0]"));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(any_contains(m, "key 'mass.inertia_kg_m2[1]': expected a number > 0 kg m^2, got -1700"))
      << m[0];
}

TEST(VehicleFile, RefusesInertiaNoRealBodyHas) {
  const auto m = errors_of(infante_with("inertia_kg_m2", "[100.0, 1700.0, 2000.0]"));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(any_contains(
      m, "key 'mass.inertia_kg_m2': principal moments of inertia must satisfy the triangle inequality"))
      << m[0];
}

TEST(VehicleFile, RefusesAddedMassOfTheWrongSign) {
  const auto m = errors_of(infante_with("Z_wdot", "4617.0"));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(any_contains(m, "key 'added_mass.Z_wdot': expected a number <= 0 kg, got 4617")) << m[0];
}

TEST(VehicleFile, RefusesAddedMassCrossTermsThatAreNotOneValue) {
  // The thesis' table has Z_qdot = -1701.9 and M_wdot = -2090.4; an ideal fluid gives one value, and
  // the file is refused rather than averaged behind the user's back.
  const auto heave = errors_of(infante_with("M_wdot", "-2090.4"));
  ASSERT_EQ(heave.size(), 1u);
  EXPECT_TRUE(
      any_contains(heave, "key 'added_mass.M_wdot': expected the value of Z_qdot, -1896.2, got -2090.4"))
      << heave[0];
  EXPECT_TRUE(any_contains(heave, "e.g. their mean -1993.3")) << heave[0];
  const auto sway = errors_of(infante_with("N_vdot", "957.0"));
  ASSERT_EQ(sway.size(), 1u);
  EXPECT_TRUE(any_contains(sway, "key 'added_mass.N_vdot': expected the value of Y_rdot, 571.95, got 957"))
      << sway[0];
}

TEST(VehicleFile, RefusesAMassMatrixThatIsNotPositiveDefinite) {
  // Heave-pitch coupling larger than sqrt((m - Z_wdot)(I_y - M_qdot)) = 4821 kg m: det < 0.
  std::string text = infante_with("Z_qdot", "-9000.0");
  text = std::regex_replace(text, std::regex("(^|\n)M_wdot *= *[^#\n]*"), "$1M_wdot = -9000.0",
                            std::regex_constants::format_first_only);
  const auto m = errors_of(text);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(any_contains(m, "table 'added_mass': the mass matrix M_RB + M_A is not positive definite"))
      << m[0];
}

TEST(VehicleFile, RefusesACentreOfGravityOrBuoyancyBeyondTheVehiclesLength) {
  // A CG far outside the hull (7.8e47 m) makes M_RB's m r^2 terms swamp the inertia about the CG,
  // and the mass matrix loses its positive definiteness in the rounding; both families bound each
  // component by the vehicle's length (INFANTE 4.215 m, REMUS 100 1.6 m).
  const auto cg = errors_of(infante_with("r_G_m", "[0.0, 0.0, 7.8e47]"));
  ASSERT_EQ(cg.size(), 1u);
  EXPECT_TRUE(any_contains(cg,
                           "key 'mass.r_G_m[2]': expected a number in [-4.215, 4.215] m (within one "
                           "vehicle length of the body origin), got 7.8e+47"))
      << cg[0];
  const auto cb = errors_of(infante_with("r_B_m", "[-4.3, 0.0, 0.0]"));
  ASSERT_EQ(cb.size(), 1u);
  EXPECT_TRUE(any_contains(cb, "key 'mass.r_B_m[0]'")) << cb[0];
  EXPECT_TRUE(errors_of(infante_with("r_B_m", "[-4.215, 0.0, -0.041]")).empty());

  std::string remus = testing::read_file(common::data_path("assets/vehicles/remus100.toml"));
  remus = std::regex_replace(remus, std::regex("(^|\n)r_G_m *= *[^#\n]*"), "$1r_G_m = [0.0, 0.0, 1.7]",
                             std::regex_constants::format_first_only);
  const auto buildup = errors_of(remus);
  ASSERT_EQ(buildup.size(), 1u);
  EXPECT_TRUE(any_contains(buildup, "key 'mass.r_G_m[2]': expected a number in [-1.6, 1.6] m")) << buildup[0];
}

TEST(VehicleFile, RefusesWeightImbalanceLargerThanTheWeight) {
  scenario::VehicleOverrides o;
  o.delta_weight = 30000.0;
  try {
    scenario::load_vehicle(infante_path(), o);
    FAIL() << "no error";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "key 'hydrostatics.delta_weight_N': W - B must be smaller in magnitude than the weight"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(set by the scenario)"), std::string::npos) << e.what();
  }
}

TEST(VehicleFile, EveryCoefficientIsRequired) {
  std::string text = testing::read_file(infante_path());
  text = std::regex_replace(text, std::regex("\nN_dr *= *[^\n]*"), "");
  const auto m = errors_of(text);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(any_contains(m, "key 'fins.N_dr': required key is missing; expected a number kg")) << m[0];
}

TEST(VehicleFile, UnknownKeysAreTypos) {
  const auto m = errors_of(infante_with("X_uu", "-35.4\nX_uuu = 1.0"));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(any_contains(m, "key 'surge.X_uuu': unknown key; did you mean 'X_uu'?")) << m[0];
}

}  // namespace
}  // namespace divesim::sim
