// Every way a scenario can be wrong gives a message with file:line:column, the dotted key and what
// was expected, and nothing is run.
#include <gtest/gtest.h>

#include "common/input_error.hpp"
#include "scenario/scenario_file.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

// A valid scenario; each test breaks one thing in it.
const std::string kValid =
    "name = \"x\"\n"                      // 1
    "duration_s = 60\n"                   // 2
    "[vehicle]\n"                         // 3
    "file = \"vehicles/infante.toml\"\n"  // 4
    "[physics]\n"                         // 5
    "step_s = 0.005\n"                    // 6
    "control_rate_hz = 50\n"              // 7
    "output_rate_hz = 10\n"               // 8
    "[initial]\n"                         // 9
    "position_m = [0, 0, 20]\n"           // 10
    "[[schedule]]\n"                      // 11
    "t_s = 0\n"                           // 12
    "thrust_N = 8.85\n";                  // 13

std::string with(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::vector<std::string> errors(const std::string& text) {
  try {
    scenario::parse_scenario(text, "x.toml", testing::assets_dir());
  } catch (const common::InputError& e) {
    return e.messages();
  }
  return {};
}

std::string only_error(const std::string& text) {
  const auto m = errors(text);
  EXPECT_EQ(m.size(), 1u) << ::testing::PrintToString(m);
  return m.empty() ? std::string{} : m.front();
}

TEST(ScenarioErrors, TheBaseScenarioIsValid) {
  const scenario::Scenario s = scenario::parse_scenario(kValid, "x.toml", testing::assets_dir());
  EXPECT_EQ(s.name, "x");
  EXPECT_EQ(s.control_ticks, 3000);
  EXPECT_EQ(s.physics.physics_steps_per_control, 4);
  EXPECT_EQ(s.physics.control_ticks_per_output, 5);
}

TEST(ScenarioErrors, UnknownKeyWithSuggestion) {
  EXPECT_EQ(only_error(with("duration_s = 60", "duraton_s = 60")),
            "x.toml:2:1: key 'duraton_s': unknown key; did you mean 'duration_s'?");
  EXPECT_EQ(only_error(with("t_s = 0\n", "t_s = 0\nstern_dg = 5\n")),
            "x.toml:13:1: key 'schedule[0].stern_dg': unknown key; did you mean 'stern_deg'?");
}

TEST(ScenarioErrors, WrongType) {
  EXPECT_EQ(only_error(with("step_s = 0.005", "step_s = \"fast\"")),
            "x.toml:6:1: key 'physics.step_s': expected a number in (0, 0.1] s, got \"fast\"");
  EXPECT_EQ(only_error("initial = 3\n" + with("[initial]\nposition_m = [0, 0, 20]\n", "")),
            "x.toml:1:1: key 'initial': expected a table, got 3");
}

TEST(ScenarioErrors, OutOfRange) {
  EXPECT_EQ(only_error(with("step_s = 0.005", "step_s = -0.01")),
            "x.toml:6:1: key 'physics.step_s': expected a number in (0, 0.1] s, got -0.01");
  EXPECT_EQ(
      only_error(with("position_m = [0, 0, 20]", "position_m = [0, 0, 20]\nattitude_deg = [0, 200, 0]")),
      "x.toml:11:20: key 'initial.attitude_deg[1]': expected a number in [-180, 180] deg, got 200");
}

TEST(ScenarioErrors, MissingRequiredKey) {
  EXPECT_EQ(only_error(with("t_s = 0\n", "")),
            "x.toml:11:1: key 'schedule[0].t_s': required key is missing; expected a number >= 0 s");
}

TEST(ScenarioErrors, BadEnumValue) {
  EXPECT_EQ(only_error(with("step_s = 0.005", "plant = \"bulet\"\nstep_s = 0.005")),
            "x.toml:6:1: key 'physics.plant': expected one of \"bullet\", \"rk4\", \"thesis_tf\", got "
            "\"bulet\"; did you mean 'bullet'?");
  EXPECT_EQ(only_error(with("file = \"vehicles/infante.toml\"",
                            "file = \"vehicles/infante.toml\"\nlinear_set = \"C\"")),
            "x.toml:5:1: key 'vehicle.linear_set': expected one of \"A\", \"B\", got \"C\"");
}

TEST(ScenarioErrors, SyntaxErrorKeepsLineAndColumn) {
  const std::string m = only_error(with("output_rate_hz = 10", "output_rate_hz = = 10"));
  EXPECT_EQ(m.rfind("x.toml:8:", 0), 0u) << m;
  EXPECT_NE(m.find("syntax error: "), std::string::npos) << m;
}

TEST(ScenarioErrors, MissingVehicleFile) {
  const std::string m = only_error(with("vehicles/infante.toml", "vehicles/nope.toml"));
  EXPECT_EQ(
      m.rfind("x.toml:4:1: key 'vehicle.file': vehicle file \"vehicles/nope.toml\" not found; looked in: ",
              0),
      0u)
      << m;
}

TEST(ScenarioErrors, ControlRateMustDivideThePhysicsRate) {
  EXPECT_EQ(
      only_error(with("control_rate_hz = 50", "control_rate_hz = 30")),
      "x.toml:7:1: key 'physics.control_rate_hz': expected an integer divisor of the physics rate 1/step_s = "
      "200 Hz, got 30 Hz (6.666666666666667 physics steps per control tick)");
  // Faster control than physics is no divisor either.
  EXPECT_NE(
      only_error(with("control_rate_hz = 50", "control_rate_hz = 400")).find("expected an integer divisor"),
      std::string::npos);
}

TEST(ScenarioErrors, OutputRateMustDivideTheControlRate) {
  EXPECT_EQ(only_error(with("output_rate_hz = 10", "output_rate_hz = 20")),
            "x.toml:8:1: key 'physics.output_rate_hz': expected an integer divisor of control_rate_hz = 50 "
            "Hz, got 20 Hz "
            "(2.5 control ticks per sample)");
}

TEST(ScenarioErrors, OutputRateIsCheckedOnlyAgainstAValidControlRate) {
  // 33 Hz divides neither 200 Hz nor is divided by 10 Hz: one mistake, one message.
  EXPECT_NE(
      only_error(with("control_rate_hz = 50", "control_rate_hz = 33")).find("key 'physics.control_rate_hz'"),
      std::string::npos);
  // A default that does not fit says it is the default.
  EXPECT_EQ(only_error(with("control_rate_hz = 50\noutput_rate_hz = 10\n", "control_rate_hz = 25\n")),
            "x.toml:5:1: key 'physics.output_rate_hz': expected an integer divisor of control_rate_hz = 25 "
            "Hz, got the "
            "default 10 Hz (2.5 control ticks per sample)");
}

TEST(ScenarioErrors, DurationMustBeWholeOutputPeriods) {
  EXPECT_EQ(only_error(with("duration_s = 60", "duration_s = 60.05")),
            "x.toml:2:1: key 'duration_s': expected a whole number of output periods (1/output_rate_hz = 0.1 "
            "s), got 60.05 s");
}

TEST(ScenarioErrors, ScheduleTimesIncreaseAndStayWithinTheRun) {
  EXPECT_EQ(only_error(kValid + "[[schedule]]\nt_s = 0\nstern_deg = 5\n"),
            "x.toml:15:1: key 'schedule[1].t_s': expected a time after the previous entry's 0 s, got 0");
  EXPECT_EQ(only_error(kValid + "[[schedule]]\nt_s = 61\nstern_deg = 5\n"),
            "x.toml:15:1: key 'schedule[1].t_s': expected a time within the run's duration_s = 60 s, got 61");
  EXPECT_EQ(only_error(kValid + "[[schedule]]\nt_s = 10\n"),
            "x.toml:14:1: table 'schedule[1]': expected at least one of stern_deg, rudder_deg, thrust_N, "
            "speed_m_s, propeller_rpm");
}

TEST(ScenarioErrors, InitialStateMustBeInTheWater) {
  EXPECT_EQ(
      only_error(with("[0, 0, 20]", "[0, 0, -1]")),
      "x.toml:10:1: key 'initial.position_m': expected a depth (third element) >= 0 m (NED, z down), got -1");
  EXPECT_EQ(only_error(with("[0, 0, 20]", "[0, 0, 250]")),
            "x.toml:10:1: key 'initial.position_m': expected a start depth above the seabed "
            "(physics.seabed_depth_m = "
            "200 m), got 250 m");
}

TEST(ScenarioErrors, NameAndDescriptionAreOneLine) {
  EXPECT_EQ(only_error(with("name = \"x\"", "name = \"x\\ny\"")),
            "x.toml:1:1: key 'name': expected a non-empty name on one line");
  EXPECT_EQ(only_error(with("name = \"x\"", "name = \"x\"\ndescription = \"\"\"\nfirst\nsecond\"\"\"")),
            "x.toml:2:1: key 'description': expected one line");
}

TEST(ScenarioErrors, ThrustLimitsMustBeOrdered) {
  EXPECT_EQ(only_error(kValid + "[actuators.thrust]\nmin_N = 50\nmax_N = 10\n"),
            "x.toml:16:1: key 'actuators.thrust.max_N': expected max_N >= min_N = 50 N, got 10");
}

TEST(ScenarioErrors, SeveralErrorsAreReportedTogetherInFileOrder) {
  std::string text = with("duration_s = 60", "duration_s = -5");
  text.replace(text.find("step_s = 0.005"), 14, "step_s = 1");
  text += "[[schedule]]\nt_s = 5\nstern_degs = 3\n";
  const auto m = errors(text);
  ASSERT_EQ(m.size(), 3u) << ::testing::PrintToString(m);  // and nothing that follows from them
  EXPECT_EQ(m[0].rfind("x.toml:2:1: key 'duration_s'", 0), 0u) << m[0];
  EXPECT_EQ(m[1].rfind("x.toml:6:1: key 'physics.step_s'", 0), 0u) << m[1];
  EXPECT_EQ(m[2], "x.toml:16:1: key 'schedule[1].stern_degs': unknown key; did you mean 'stern_deg'?");
}

TEST(ScenarioErrors, ErrorsInTheVehicleFileNameTheVehicleFile) {
  testing::TempDir dir;
  std::string vehicle = testing::read_file(testing::assets_dir() / "vehicles" / "infante.toml");
  vehicle.replace(vehicle.find("mass_kg = 2234.5"), 16, "mass_kg = -1");
  testing::write_file(dir / "heavy.toml", vehicle);
  testing::write_file(dir / "s.toml", with("vehicles/infante.toml", "heavy.toml"));  // beside the scenario
  try {
    scenario::load_scenario(dir / "s.toml");
    FAIL() << "no error";
  } catch (const common::InputError& e) {
    ASSERT_EQ(e.messages().size(), 1u) << e.what();
    EXPECT_NE(e.messages()[0].find((dir / "heavy.toml").string() + ":"), std::string::npos)
        << e.messages()[0];
    EXPECT_NE(e.messages()[0].find("key 'mass.mass_kg': expected a number > 0 kg, got -1"), std::string::npos)
        << e.messages()[0];
  }
}

TEST(ScenarioErrors, OverridesAreRangeChecked) {
  EXPECT_EQ(only_error(with("file = \"vehicles/infante.toml\"",
                            "file = \"vehicles/infante.toml\"\ngravity_m_s2 = 98.1")),
            "x.toml:5:1: key 'vehicle.gravity_m_s2': expected a number in [9.7, 9.9] m/s^2, got 98.1");
}

}  // namespace
}  // namespace divesim::sim
