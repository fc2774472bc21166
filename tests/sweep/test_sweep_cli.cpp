// `divesim sweep` as a user (and a Slurm job array) runs it: a whole sweep, the same sweep in shards
// merged with `divesim sweep merge` (the same bytes), one run repeated with its telemetry and then
// reproduced by `divesim run`, and the exit statuses of bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <utility>

#include "scenario/toml_writer.hpp"
#include "support/cli_run.hpp"
#include "sweep/sweep_test_support.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

using Result = testing::CliResult;

// Runs divesim with the arguments (each quoted for the shell), capturing its streams.
Result divesim(const testing::TempDir& dir, const std::vector<std::string>& args) {
  return testing::run_cli(DIVESIM_EXE, dir, args);
}

std::map<std::string, std::string> contents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[std::filesystem::relative(e.path(), dir).string()] = testing::read_file(e.path());
  return files;
}

const std::string kSweep = testing::sweep_data("small_sweep.toml").string();

TEST(SweepCli, ShardsMergedOnTheCommandLineEqualTheWholeSweep) {
  testing::TempDir dir;
  const Result whole = divesim(dir, {"sweep", kSweep, "-o", (dir / "whole").string(), "-q"});
  ASSERT_EQ(whole.status, 0) << whole.err;
  EXPECT_NE(whole.out.find("2 controllers x 1 manoeuvres x 2 disturbances x 3 samples = 12 runs"),
            std::string::npos)
      << whole.out;
  EXPECT_NE(whole.out.find("bs vs pid on iae_m_s"), std::string::npos) << whole.out;
  for (const char* k : {"1/2", "2/2"}) {
    const Result part = divesim(dir, {"sweep", kSweep, "--shard", k, "--threads", "1", "-o",
                                      (dir / ("part" + std::string(1, k[0]))).string(), "-q"});
    ASSERT_EQ(part.status, 0) << part.err;
    EXPECT_NE(part.out.find("shard " + std::string(k) + ": 6 runs"), std::string::npos) << part.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "part1" / "summary.json"));  // a shard has no summary
  const Result merged = divesim(dir, {"sweep", "merge", (dir / "part2").string(), (dir / "part1").string(),
                                      "-o", (dir / "merged").string()});
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(contents(dir / "merged"), contents(dir / "whole"));
}

TEST(SweepCli, OneRunRepeatedWithItsTelemetryIsReproducedByDivesimRun) {
  testing::TempDir dir;
  const Result one = divesim(dir, {"sweep", kSweep, "--run", "10", "-o", (dir / "run10").string()});
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("case bs__dive3m__all, sample 1"), std::string::npos) << one.out;
  for (const char* f : {"telemetry.csv", "scenario.toml", "metrics.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / "run10" / f)) << f;
  const Result again =
      divesim(dir, {"run", (dir / "run10" / "scenario.toml").string(), "-o", (dir / "again").string(), "-q"});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(testing::read_file(dir / "again" / "telemetry.csv"),
            testing::read_file(dir / "run10" / "telemetry.csv"));
}

// summary.json is JSON whatever the description holds: a tab (a control character) comes out as \t.
TEST(SweepCli, SummaryJsonEscapesControlCharactersInTheDescription) {
  testing::TempDir dir;
  std::string sweep = testing::read_file(kSweep);
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"description = \"test sweep\"",
                                            "description = \"tab\\there \\\"quoted\\\"\""},
        {"scenario = \"small_base.toml\"",
         "scenario = " + scenario::toml_quote(testing::sweep_data("small_base.toml").string())},
        {"samples = 3", "samples = 1"}}) {
    const auto at = sweep.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    sweep.replace(at, from.size(), to);
  }
  testing::write_file(dir / "tab.toml", sweep);
  const Result r = divesim(dir, {"sweep", (dir / "tab.toml").string(), "-o", (dir / "out").string(), "-q"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = testing::read_file(dir / "out" / "summary.json");
  EXPECT_NE(json.find("\"description\": \"tab\\there \\\"quoted\\\"\""), std::string::npos) << json;
  const std::string check =
      "python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); "
      "sys.exit(d[\"description\"] != \"tab\\there \\\"quoted\\\"\")' " +
      testing::shell_quoted((dir / "out" / "summary.json").string());
  EXPECT_EQ(std::system(check.c_str()), 0) << json;
}

TEST(SweepCli, BadInputExitsTwoAndRunsNothing) {
  testing::TempDir dir;
  const Result shard = divesim(dir, {"sweep", kSweep, "--shard", "3/2", "-o", (dir / "x").string()});
  EXPECT_EQ(shard.status, 2);
  EXPECT_NE(shard.err.find("expected a shard K/N with 1 <= K <= N"), std::string::npos) << shard.err;
  const Result missing = divesim(dir, {"sweep", (dir / "none.toml").string(), "-o", (dir / "y").string()});
  EXPECT_EQ(missing.status, 2);
  const Result run = divesim(dir, {"sweep", kSweep, "--run", "12", "-o", (dir / "z").string()});
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("the sweep has runs 0..11"), std::string::npos) << run.err;
  ASSERT_EQ(divesim(dir, {"sweep", kSweep, "--shard", "1/2", "-o", (dir / "p1").string(), "-q"}).status, 0);
  const Result merge = divesim(dir, {"sweep", "merge", (dir / "p1").string(), "-o", (dir / "m").string()});
  EXPECT_EQ(merge.status, 2);
  EXPECT_NE(merge.err.find("shards missing: 2 (of 2)"), std::string::npos) << merge.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m" / "summary.json"));
}

}  // namespace
}  // namespace divesim
