// Malformed and physically meaningless inputs, each derived from a shipped file by one edit: every
// one must be refused with sim::InputError whose messages all start "file:line:column:", one of
// them naming what was expected. The counts are quoted in docs/reliability.md.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/vehicle_file.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

struct Edit {
  const char* what;  // the mistake, for the failure message
  const char* find;  // text of the shipped file to replace (must occur), "" = append
  const char* replace;
  const char* expected;  // a fragment of the first message
};

std::string apply(std::string text, const Edit& e) {
  if (std::string(e.find).empty()) return text + "\n" + e.replace + "\n";
  const auto at = text.find(e.find);
  if (at == std::string::npos)
    ADD_FAILURE() << e.what << ": '" << e.find << "' not in the base file";
  else
    text.replace(at, std::string(e.find).size(), e.replace);
  return text;
}

// Refused; every message located in the file; one of them gives the expected reason.
template <typename Load>
void expect_refused(const std::string& file, const Edit& e, Load load) {
  SCOPED_TRACE(e.what);
  // Every message contains the empty string: an empty fragment would accept any reason.
  ASSERT_STRNE(e.expected, "") << "no expected reason given";
  try {
    load();
    ADD_FAILURE() << "accepted";
  } catch (const common::InputError& error) {
    ASSERT_FALSE(error.messages().empty());
    const std::regex located("^" + std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                             R"(:[0-9]+(:[0-9]+)?: )");
    bool explained = false;
    for (const std::string& m : error.messages()) {
      EXPECT_TRUE(std::regex_search(m, located)) << m;
      explained = explained || m.find(e.expected) != std::string::npos;
    }
    EXPECT_TRUE(explained) << error.what();
  }
}

const std::filesystem::path kBaseScenario =
    std::filesystem::path(DIVESIM_SOURCE_DIR) / "tests/robustness/base.toml";

const std::vector<Edit> kScenarioEdits = {
    {"misspelt key", "duration_s = 400", "duraton_s = 400", "did you mean 'duration_s'?"},
    {"misspelt section", "[physics]", "[physcs]", "did you mean 'physics'?"},
    {"misspelt plant", "plant = \"bullet\"", "plant = \"bulet\"", "did you mean 'bullet'?"},
    {"negative duration", "duration_s = 400", "duration_s = -400", "key 'duration_s': expected"},
    {"infinite duration", "duration_s = 400", "duration_s = inf",
     "key 'duration_s': expected a finite number"},
    {"NaN duration", "duration_s = 400", "duration_s = nan", "key 'duration_s': expected a finite number"},
    {"duration as text", "duration_s = 400", "duration_s = \"400\"", "key 'duration_s': expected"},
    {"duration not whole output periods", "duration_s = 400", "duration_s = 400.05",
     "whole number of output periods"},
    {"zero step", "step_s = 0.005", "step_s = 0.0", "key 'physics.step_s': expected"},
    {"negative step", "step_s = 0.005", "step_s = -0.005", "key 'physics.step_s': expected"},
    {"NaN step", "step_s = 0.005", "step_s = nan", "key 'physics.step_s': expected a finite number"},
    {"step too coarse for the fastest pole at 10 m/s",
     "step_s = 0.005\ncontrol_rate_hz = 50\noutput_rate_hz = 10\n\n[initial]\nposition_m = [0.0, 0.0, 10.0]\n"
     "velocity_m_s = [0.5, 0.0, 0.0]",
     "step_s = 0.1\ncontrol_rate_hz = 10\noutput_rate_hz = 10\n\n[initial]\nposition_m = [0.0, 0.0, 10.0]\n"
     "velocity_m_s = [10.0, 0.0, 0.0]",
     "key 'physics.step_s': expected at most"},
    {"control rate not a divisor", "control_rate_hz = 50", "control_rate_hz = 30",
     "expected an integer divisor"},
    {"output rate not a divisor", "output_rate_hz = 10", "output_rate_hz = 7", "expected an integer divisor"},
    {"negative seed", "seed = 1", "seed = -1", "key 'seed'"},
    {"duplicate key", "seed = 1", "seed = 1\nseed = 2", "cannot redefine existing integer 'seed'"},
    {"syntax error", "seed = 1", "seed = = 1", "syntax error: Error while parsing value"},
    {"missing vehicle file", "file = \"vehicles/infante.toml\"", "file = \"vehicles/nope.toml\"",
     "not found; looked in"},
    {"negative gravity", "gravity_m_s2 = 9.80", "gravity_m_s2 = -9.80",
     "key 'vehicle.gravity_m_s2': expected"},
    {"W - B beyond the weight", "delta_weight_N = 0.0", "delta_weight_N = 1e9",
     "key 'vehicle.delta_weight_N': expected"},
    {"two-element velocity", "velocity_m_s = [0.5, 0.0, 0.0]", "velocity_m_s = [0.5, 0.0]", "velocity_m_s"},
    {"NaN velocity", "velocity_m_s = [0.5, 0.0, 0.0]", "velocity_m_s = [nan, 0.0, 0.0]", "velocity_m_s"},
    {"start below the seabed", "position_m = [0.0, 0.0, 10.0]", "position_m = [0.0, 0.0, 300.0]", "seabed"},
    {"command after the end", "t_s = 220", "t_s = 500", "expected a time within the run's duration_s"},
    {"stern limit beyond stall", "", "[actuators.stern]\nlimit_deg = 40", "stall angle"},
    {"rudder limit beyond stall", "", "[actuators.rudder]\nlimit_deg = 30", "stall angle"},
    {"thrust max below min", "", "[actuators.thrust]\nmin_N = 10\nmax_N = 5", "expected max_N >= min_N"},
    {"negative fin rate", "", "[actuators.stern]\nrate_deg_s = -10",
     "key 'actuators.stern.rate_deg_s': expected"},
    {"stern command in NaN", "stern_deg = 15.0", "stern_deg = nan", "stern_deg"},
    {"unknown controller", "", "[control]\ncontroller = \"fuzy_mrac\"", "fuzy_mrac"},
};

const std::vector<Edit> kVehicleEdits = {
    {"negative mass", "mass_kg = 2234.5", "mass_kg = -2234.5", "key 'mass.mass_kg': expected"},
    {"zero mass", "mass_kg = 2234.5", "mass_kg = 0", "key 'mass.mass_kg': expected"},
    {"NaN mass", "mass_kg = 2234.5", "mass_kg = nan", "key 'mass.mass_kg': expected a finite number"},
    {"missing mass", "mass_kg = 2234.5", "", "key 'mass.mass_kg': required key is missing"},
    {"misspelt mass", "mass_kg = 2234.5", "mas_kg = 2234.5", "did you mean 'mass_kg'?"},
    {"inertia violating the triangle inequality", "inertia_kg_m2 = [700.0, 1700.0, 2000.0]",
     "inertia_kg_m2 = [700.0, 1700.0, 5000.0]", "triangle inequality"},
    {"negative inertia", "inertia_kg_m2 = [700.0, 1700.0, 2000.0]",
     "inertia_kg_m2 = [700.0, -1700.0, 2000.0]", "inertia_kg_m2"},
    {"added mass making M indefinite", "Z_qdot = -1896.2                 # [D]\nM_wdot = -1896.2",
     "Z_qdot = -9000.0\nM_wdot = -9000.0", "not positive definite"},
    {"added-mass cross pair given two values", "M_wdot = -1896.2", "M_wdot = -2090.4",
     "key 'added_mass.M_wdot': expected the value of Z_qdot, -1896.2, got -2090.4"},
    {"zero length", "length_m = 4.215", "length_m = 0", "key 'vehicle.length_m': expected"},
    {"negative water density", "water_density_kg_m3 = 1030.0", "water_density_kg_m3 = -1030.0",
     "key 'vehicle.water_density_kg_m3': expected"},
    {"zero stall angle", "stall_angle_deg = 25.0", "stall_angle_deg = 0",
     "key 'fins.stall_angle_deg': expected"},
    {"stall beyond 90 deg", "stall_angle_deg = 25.0", "stall_angle_deg = 120",
     "key 'fins.stall_angle_deg': expected"},
    {"unknown linear set", "linear_set = \"B\"", "linear_set = \"C\"", "linear_set"},
    {"positive quadratic drag", "X_uu = -35.4", "X_uu = 35.4", "key 'surge.X_uu': expected"},
};

const std::vector<Edit> kTelemetryEdits = {
    {"not a telemetry file", "# divesim telemetry 1", "# something else", "expected the first line"},
    {"missing complete", "# complete: true\n", "", "metadata 'complete' is missing"},
    {"bad complete", "# complete: true", "# complete: yes", "expected true or false"},
    {"unknown metadata", "# complete: true", "# complete: true\n# colour: blue", "unknown metadata key"},
    {"wrong header", "t_s,x_m", "t,x_m", "header column 1"},
    {"short row", "\n0.1,", "\n0.1,1,", "fields as in the header"},
    {"text in a number", "\n0.2,0", "\n0.2,z", "expected a number"},
    {"time going back", "\n0.2,", "\n0.05,", "expected a finite time after"},
    {"NaN time", "\n0.2,", "\nnan,", "expected a finite time"},
    {"gain name with a comma (fuzz_telemetry)", "# complete: true", "# gain a,b: 1\n# complete: true",
     "expected a gain name without"},
    {"carriage return in a value (fuzz_telemetry)", "# scenario: default", "# scenario: def\rault",
     "got a carriage return in it"},
};

TEST(MalformedInputs, EveryScenarioEditIsRefusedWithItsLocationAndReason) {
  const std::string base = testing::read_file(kBaseScenario);
  const auto dir = testing::assets_dir() / "scenarios";
  for (const Edit& e : kScenarioEdits) {
    const std::string text = apply(base, e);
    expect_refused("bad.toml", e, [&] { scenario::parse_scenario(text, "bad.toml", dir); });
  }
  std::cout << "[ robustness ] " << kScenarioEdits.size() << " malformed scenarios refused\n";
}

TEST(MalformedInputs, EveryVehicleEditIsRefusedWithItsLocationAndReason) {
  testing::TempDir tmp;
  const std::string base = testing::read_file(testing::assets_dir() / "vehicles" / "infante.toml");
  const auto path = tmp / "vehicle.toml";
  for (const Edit& e : kVehicleEdits) {
    testing::write_file(path, apply(base, e));
    expect_refused(path.string(), e, [&] { scenario::load_vehicle(path); });
  }
  std::cout << "[ robustness ] " << kVehicleEdits.size() << " malformed vehicles refused\n";
}

TEST(MalformedInputs, EveryTelemetryEditIsRefusedWithItsLocationAndReason) {
  const std::string base = testing::read_file(std::filesystem::path(DIVESIM_SOURCE_DIR) /
                                              "tests/fuzz/corpus/telemetry/open_loop.csv");
  ASSERT_NO_THROW(telemetry::parse_telemetry_csv(base, "base.csv"));  // the edits, not the base, are wrong
  for (const Edit& e : kTelemetryEdits) {
    const std::string text = apply(base, e);
    expect_refused("bad.csv", e, [&] { telemetry::parse_telemetry_csv(text, "bad.csv"); });
  }
  std::cout << "[ robustness ] " << kTelemetryEdits.size() << " malformed telemetry files refused\n";
}

// The unedited files load: the refusals above come from the edits.
TEST(MalformedInputs, TheBaseFilesLoad) {
  EXPECT_NO_THROW(scenario::parse_scenario(testing::read_file(kBaseScenario), "ok.toml",
                                           testing::assets_dir() / "scenarios"));
  EXPECT_NO_THROW(scenario::load_vehicle(testing::assets_dir() / "vehicles" / "infante.toml"));
}

}  // namespace
}  // namespace divesim
