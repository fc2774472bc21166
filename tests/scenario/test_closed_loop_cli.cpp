// `divesim run` on a closed-loop scenario writes metrics.json; `divesim compare` runs several
// controllers and tabulates them; `divesim controllers` lists and describes them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "support/cli_run.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

using Result = testing::CliResult;

// The number after "key": in metrics.json; a test failure (and NaN) when the key is missing or its
// value is not a number (null, for a figure the run never reached).
double json_number(const std::string& json, const std::string& key) {
  const std::string prefix = "\"" + key + "\": ";
  const auto at = json.find(prefix);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << prefix << "in\n" << json;
    return std::nan("");
  }
  const char* begin = json.c_str() + at + prefix.size();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) {
    ADD_FAILURE() << key << " is not a number in\n" << json;
    return std::nan("");
  }
  return value;
}

// Runs divesim with the arguments (each quoted for the shell), capturing its streams.
Result divesim(const testing::TempDir& dir, const std::vector<std::string>& args) {
  return testing::run_cli(DIVESIM_EXE, dir, args);
}

TEST(ClosedLoopCli, RunWritesMetricsJson) {
  testing::TempDir dir;
  const Result r = divesim(dir, {"run", "backstepping_3m", "-o", (dir / "out").string(), "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("depth      t90 "), std::string::npos) << r.out;
  const std::string json = testing::read_file(dir / "out" / "metrics.json");
  EXPECT_NE(json.find("\"controller\": \"backstepping\""), std::string::npos) << json;
  const double t90 = json_number(json, "rise_time_t90_s");  // the 3 m step's rise time: 70-80 s
  EXPECT_GE(t90, 70.0) << json;
  EXPECT_LE(t90, 80.0) << json;
  // The controller's signals and gains read back from telemetry.csv.
  const telemetry::Telemetry t = telemetry::read_telemetry_csv(dir / "out" / "telemetry.csv");
  EXPECT_EQ(t.controller, "backstepping");
  EXPECT_NE(std::find(t.signal_names.begin(), t.signal_names.end(), "V[-]"), t.signal_names.end());
  EXPECT_NE(std::find(t.signal_names.begin(), t.signal_names.end(), "speed_hold.thrust_cmd[N]"),
            t.signal_names.end());
  EXPECT_EQ(t.gains.at("k_z"), 0.05);
  EXPECT_EQ(t.samples.size(), 6001u);
  EXPECT_TRUE(std::isfinite(t.samples.back().depth_ref));
  // Same run, same bytes.
  const Result again = divesim(dir, {"run", "backstepping_3m", "-o", (dir / "again").string(), "-q"});
  ASSERT_EQ(again.status, 0);
  EXPECT_EQ(testing::read_file(dir / "again" / "metrics.json"), json);
}

TEST(ClosedLoopCli, CompareRunsEachControllerAndPrintsATable) {
  testing::TempDir dir;
  const Result r = divesim(dir, {"compare", "backstepping_3m", "--controllers", "backstepping,pid,fuzzy_pid",
                                 "-o", (dir / "cmp").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("controller"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("t90 s"), std::string::npos) << r.out;
  for (const char* name : {"backstepping", "pid", "fuzzy_pid"}) {
    EXPECT_NE(r.out.find(std::string("\n") + name + " "), std::string::npos) << name << "\n" << r.out;
    EXPECT_TRUE(std::filesystem::exists(dir / "cmp" / name / "telemetry.csv")) << name;
    EXPECT_NE(testing::read_file(dir / "cmp" / name / "metrics.json")
                  .find(std::string("\"controller\": \"") + name),
              std::string::npos);
  }
}

TEST(ClosedLoopCli, CompareCarriesTheNominalModelButNotTheTuning) {
  // backstepping_mismatch tells its controller a wrong M_uw; the fixed-model backstepping is told
  // the same and keeps the offset the adaptive one removes.
  testing::TempDir dir;
  const Result r = divesim(dir, {"compare", "backstepping_mismatch", "--controllers",
                                 "backstepping,backstepping_adaptive", "-o", (dir / "cmp").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(testing::read_file(dir / "cmp" / "backstepping" / "scenario.toml").find("M_uw = 5785.5"),
            std::string::npos);
  const auto final_depth = [&](const char* name) {
    return json_number(testing::read_file(dir / "cmp" / name / "metrics.json"), "final_depth_m");
  };
  EXPECT_GT(std::abs(final_depth("backstepping") - 20.0), 0.05);
  EXPECT_LT(std::abs(final_depth("backstepping_adaptive") - 20.0), 0.01);
}

TEST(ClosedLoopCli, CompareRefusesBadNamesAndOpenLoopScenariosBeforeRunning) {
  testing::TempDir dir;
  const Result typo = divesim(
      dir, {"compare", "backstepping_3m", "--controllers", "pid,backsteping", "-o", (dir / "a").string()});
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.err.find("did you mean 'backstepping'"), std::string::npos) << typo.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
  const Result pitch =
      divesim(dir, {"compare", "backstepping_3m", "--controllers", "mrac_mit", "-o", (dir / "b").string()});
  EXPECT_EQ(pitch.status, 2);
  EXPECT_NE(pitch.err.find("pitch loop"), std::string::npos) << pitch.err;
  const Result open =
      divesim(dir, {"compare", "rudder_turn", "--controllers", "pid", "-o", (dir / "c").string()});
  EXPECT_EQ(open.status, 2);
  EXPECT_NE(open.err.find("open loop"), std::string::npos) << open.err;
}

TEST(ClosedLoopCli, ControllersListsAndDescribes) {
  testing::TempDir dir;
  const Result list = divesim(dir, {"controllers"});
  ASSERT_EQ(list.status, 0);
  EXPECT_NE(list.out.find("fuzzy_mrac "), std::string::npos);
  EXPECT_NE(list.out.find("[pitch loop]"), std::string::npos);
  const Result one = divesim(dir, {"controllers", "backstepping_adaptive"});
  ASSERT_EQ(one.status, 0);
  EXPECT_NE(one.out.find("gamma_M_0 = 2e+06"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("hat_M_0 [N m]"), std::string::npos) << one.out;
  EXPECT_EQ(divesim(dir, {"controllers", "nope"}).status, 2);
}

}  // namespace
}  // namespace divesim
