// The divesim executable as a user runs it: exit statuses, nothing written on bad input, a shipped
// scenario runs, reruns are byte-identical, the resolved copy reproduces the run.
#include <gtest/gtest.h>

#include <cstdlib>

#include "scenario/scenario_file.hpp"
#include "support/cli_run.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

using Result = testing::CliResult;

// Runs divesim with the arguments (each quoted for the shell), capturing its streams.
Result divesim(const testing::TempDir& dir, const std::vector<std::string>& args) {
  return testing::run_cli(DIVESIM_EXE, dir, args);
}

TEST(Cli, BadScenarioExitsTwoWithTheMessageAndWritesNothing) {
  testing::TempDir dir;
  testing::write_file(dir / "x.toml", "name = \"x\"\nduraton_s = 60\n");
  const auto out = dir / "out";
  const Result r = divesim(dir, {"run", (dir / "x.toml").string(), "-o", out.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find((dir / "x.toml").string() +
                       ":2:1: key 'duraton_s': unknown key; did you mean 'duration_s'?"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(std::filesystem::exists(out));  // not even the directory
}

TEST(Cli, BadScenarioLeavesAnExistingOutputDirectoryAlone) {
  testing::TempDir dir;
  testing::write_file(dir / "x.toml", "[physics]\nstep_s = 0.005\ncontrol_rate_hz = 30\n");
  std::filesystem::create_directories(dir / "out");
  const Result r = divesim(dir, {"run", (dir / "x.toml").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("key 'physics.control_rate_hz': expected an integer divisor"), std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir / "out"));
}

TEST(Cli, MissingScenarioFileExitsTwo) {
  testing::TempDir dir;
  const Result r = divesim(dir, {"run", (dir / "nope.toml").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope.toml: cannot open: No such file or directory"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, MisspeltScenarioNameSaysSoAndSuggestsTheShippedOne) {
  testing::TempDir dir;
  const Result typo = divesim(dir, {"run", "defualt", "-o", (dir / "out").string()});
  EXPECT_EQ(typo.status, 2);
  EXPECT_EQ(typo.err,
            "unknown scenario 'defualt': no such file and no shipped scenario of that name; did you mean "
            "'default'?\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  const Result with_extension = divesim(dir, {"run", "neutral_hodl.toml", "-o", (dir / "out").string()});
  EXPECT_EQ(with_extension.status, 2);
  EXPECT_EQ(
      with_extension.err,
      "unknown scenario 'neutral_hodl.toml': no such file and no shipped scenario of that name; did you mean "
      "'neutral_hold'?\n");
  const Result nothing_close = divesim(dir, {"run", "zzzz", "-o", (dir / "out").string()});
  EXPECT_EQ(nothing_close.status, 2);
  EXPECT_EQ(nothing_close.err,
            "unknown scenario 'zzzz': no such file and no shipped scenario of that name\n");
  // A shipped name given with its extension still runs it.
  EXPECT_EQ(divesim(dir, {"run", "neutral_hold.toml", "-o", (dir / "ok").string(), "-q"}).status, 0);
}

TEST(Cli, UnwritableOutputDirectoryFailsBeforeSimulating) {
  testing::TempDir dir;
  testing::write_file(dir / "file", "x");
  const Result r = divesim(dir, {"run", "neutral_hold", "-o", (dir / "file" / "out").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot create output directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // no summary: nothing was simulated
}

TEST(Cli, ShippedScenarioRunsAndSummarises) {
  testing::TempDir dir;
  const Result r = divesim(dir, {"run", "neutral_hold", "-o", (dir / "out").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("simulated  600 s of 600 s: 30000 control ticks, 120000 physics steps"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("depth      20.000 -> 20.000 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("speed      final u 0.500 m/s"), std::string::npos) << r.out;
  const telemetry::Telemetry t = telemetry::read_telemetry_csv(dir / "out" / "telemetry.csv");
  EXPECT_EQ(t.samples.size(), 6001u);
  EXPECT_TRUE(t.complete);
  EXPECT_EQ(scenario::load_scenario(dir / "out" / "scenario.toml").name, "neutral_hold");
  // Only the three outputs (telemetry.csv, scenario.toml, metrics.json): no temporaries, no probe files.
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir / "out")) ++n;
  EXPECT_EQ(n, 3u);
}

TEST(Cli, RerunsAreByteIdenticalAndTheResolvedCopyReproducesTheRun) {
  testing::TempDir dir;
  const std::string scenario = testing::shipped_scenario("stern_plus40").string();
  ASSERT_EQ(divesim(dir, {"run", scenario, "-o", (dir / "a").string()}).status, 0);
  ASSERT_EQ(divesim(dir, {"run", scenario, "-o", (dir / "b").string()}).status, 0);
  const std::string a = testing::read_file(dir / "a" / "telemetry.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(testing::read_file(dir / "b" / "telemetry.csv"), a);
  ASSERT_EQ(divesim(dir, {"run", (dir / "a" / "scenario.toml").string(), "-o", (dir / "c").string()}).status,
            0);
  EXPECT_EQ(testing::read_file(dir / "c" / "telemetry.csv"), a);
}

// run, compare and render write a run's files through one writer (sim/run_output.hpp): the same
// scenario gives the same telemetry.csv, scenario.toml and metrics.json from each of them.
TEST(Cli, EveryCommandThatSimulatesWritesTheSameRunFiles) {
  testing::TempDir dir;
  ASSERT_EQ(divesim(dir, {"run", "backstepping_3m", "-o", (dir / "run").string(), "-q"}).status, 0);
  const Result compared = divesim(
      dir, {"compare", "backstepping_3m", "--controllers", "backstepping", "-o", (dir / "compare").string()});
  ASSERT_EQ(compared.status, 0) << compared.err;
  std::vector<std::filesystem::path> dirs = {dir / "compare" / "backstepping"};
#ifdef DIVESIM_TEST_RENDER
  const Result rendered = divesim(dir, {"render", "backstepping_3m", "-o", (dir / "render").string(), "--t1",
                                        "0.5", "--size", "128x72", "--no-plots", "-q"});
  ASSERT_EQ(rendered.status, 0) << rendered.err;
  dirs.push_back(dir / "render");
#endif
  for (const char* file : {"telemetry.csv", "scenario.toml", "metrics.json"}) {
    const std::string expected = testing::read_file(dir / "run" / file);
    ASSERT_FALSE(expected.empty()) << file;
    for (const auto& d : dirs) EXPECT_EQ(testing::read_file(d / file), expected) << (d / file).string();
  }
}

TEST(Cli, ScenariosListsEveryShippedFile) {
  testing::TempDir dir;
  const Result r = divesim(dir, {"scenarios"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& e : std::filesystem::directory_iterator(testing::assets_dir() / "scenarios")) {
    if (e.path().extension() != ".toml") continue;
    const scenario::Scenario s = scenario::load_scenario(e.path());
    EXPECT_NE(r.out.find(s.name + "  "), std::string::npos) << s.name;
    EXPECT_NE(r.out.find(s.description + "\n"), std::string::npos) << s.description;
  }
  EXPECT_EQ(r.out.find("INVALID"), std::string::npos) << r.out;
}

TEST(Cli, VersionHelpAndUsageErrors) {
  testing::TempDir dir;
  const Result v = divesim(dir, {"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("divesim ", 0), 0u) << v.out;
  const Result help = divesim(dir, {"run", "--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("default: out/<scenario name>"), std::string::npos) << help.out;
  EXPECT_EQ(divesim(dir, {}).status, 2);       // a command is required
  EXPECT_EQ(divesim(dir, {"fly"}).status, 2);  // no such command
  const Result extra = divesim(dir, {"run", "neutral_hold", "-o", (dir / "o").string(), "--bogus"});
  EXPECT_EQ(extra.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

}  // namespace
}  // namespace divesim
