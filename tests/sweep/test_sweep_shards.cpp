// Determinism of a sweep: a merge of shards is the single run byte for byte, the thread count and the
// order of the runs change nothing, a run alone is the run in the sweep, records read back exactly,
// and a merge refuses what is not all of one sweep.
#include <gtest/gtest.h>

#include <map>

#include "common/input_error.hpp"
#include "sweep/output.hpp"
#include "sweep/records.hpp"
#include "sweep/sweep_test_support.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

using testing::small_sweep;
using testing::small_sweep_records;

// Every file under dir, by relative path, with its bytes.
std::map<std::string, std::string> contents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[std::filesystem::relative(e.path(), dir).string()] = testing::read_file(e.path());
  return files;
}

void write_shards(const std::filesystem::path& root, std::int64_t n,
                  std::vector<std::filesystem::path>& dirs) {
  const sweep::SweepFiles files = sweep::sweep_files(small_sweep());
  for (std::int64_t k = n; k >= 1; --k) {  // in reverse: the order of the shards must not matter
    const sweep::ShardSpec shard{k, n};
    const auto indices = sweep::shard_indices(small_sweep().run_count(), shard);
    const auto records = sweep::run_sweep(small_sweep(), indices, 1);
    dirs.push_back(root / ("shard" + std::to_string(k)));
    sweep::write_sweep_shard(dirs.back(), files, shard, records);
  }
}

TEST(SweepShards, StridedShardsCoverEveryRunOnce) {
  EXPECT_EQ(sweep::shard_indices(10, {1, 3}), (std::vector<std::int64_t>{0, 3, 6, 9}));
  EXPECT_EQ(sweep::shard_indices(10, {3, 3}), (std::vector<std::int64_t>{2, 5, 8}));
  EXPECT_TRUE(sweep::shard_indices(2, {3, 3}).empty());
  EXPECT_EQ(sweep::parse_shard("3/16").index, 3);
  EXPECT_EQ(sweep::parse_shard("3/16").count, 16);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "2/3x", ""})
    EXPECT_THROW(sweep::parse_shard(bad), std::invalid_argument) << bad;
}

TEST(SweepShards, MergedShardsEqualTheSingleRunByteForByte) {
  testing::TempDir tmp;
  sweep::write_sweep_result(tmp / "single", sweep::sweep_files(small_sweep()), small_sweep_records());
  const auto single = contents(tmp / "single");
  for (const char* name : {"plan.toml", "runs.csv", "traces.csv", "summary.json", "summary.csv",
                           "envelopes.csv", "cases/bs__dive3m__all.toml"})
    EXPECT_TRUE(single.contains(name)) << name;
  for (std::int64_t n : {3, 5, 12}) {  // even, uneven, one run per shard
    std::vector<std::filesystem::path> dirs;
    write_shards(tmp / ("of" + std::to_string(n)), n, dirs);
    const sweep::MergedSweep merged = sweep::read_shards(dirs);
    const auto out = tmp / ("merged" + std::to_string(n));
    sweep::write_sweep_result(out, merged.files, merged.records);
    const auto result = contents(out);
    ASSERT_EQ(result.size(), single.size()) << n << " shards";
    for (const auto& [name, bytes] : single)
      EXPECT_TRUE(result.at(name) == bytes) << name << " differs, " << n << " shards";
  }
}

TEST(SweepShards, TheThreadCountAndTheRunOrderChangeNothing) {
  const sweep::SweepDefinition& def = small_sweep();
  const sweep::SweepPlan plan = sweep::plan_of(def);
  const std::string runs = sweep::runs_csv(plan, small_sweep_records());
  const std::string traces = sweep::traces_csv(plan, small_sweep_records());
  for (unsigned threads : {1u, 3u, 7u}) {
    const auto records = sweep::run_sweep(def, testing::all_runs(def), threads);
    EXPECT_EQ(sweep::runs_csv(plan, records), runs) << threads << " threads";
    EXPECT_EQ(sweep::traces_csv(plan, records), traces) << threads << " threads";
  }
  // One run on its own is the same run.
  const sweep::RunRecord alone = sweep::run_one(def, 7);
  const sweep::RunRecord& in_sweep = small_sweep_records()[7];
  EXPECT_EQ(sweep::runs_csv(plan, std::span(&alone, 1)), sweep::runs_csv(plan, std::span(&in_sweep, 1)));
}

TEST(SweepShards, RunsAreRandomAndPairedAcrossControllers) {
  const auto& r = small_sweep_records();
  const sweep::SweepDefinition& def = small_sweep();
  // Run i = (case, sample): pid's and bs's runs of a sample share the plant; samples differ.
  for (std::int64_t s = 0; s < def.samples; ++s) {
    const auto pid = static_cast<std::size_t>(1 * def.samples + s),
               bs = static_cast<std::size_t>(3 * def.samples + s);
    EXPECT_EQ(r[pid].plant, r[bs].plant);
    EXPECT_EQ(r[pid].seed, r[bs].seed);
  }
  EXPECT_NE(r[0].plant, r[1].plant);
  // The disturbances act: the same plant and controller in calm water and in "all" end differently.
  EXPECT_NE(r[0].depth.back(), r[3].depth.back());
  // A different sweep seed gives other plants.
  sweep::SweepDefinition other = def;
  other.seed += 1;
  EXPECT_NE(sweep::run_one(other, 0).plant, r[0].plant);
}

TEST(SweepShards, RecordsReadBackToTheSameDoubles) {
  testing::TempDir tmp;
  const sweep::SweepPlan plan = sweep::plan_of(small_sweep());
  testing::write_file(tmp / "runs.csv", sweep::runs_csv(plan, small_sweep_records()));
  testing::write_file(tmp / "traces.csv", sweep::traces_csv(plan, small_sweep_records()));
  const auto back = sweep::read_records(plan, tmp / "runs.csv", tmp / "traces.csv");
  ASSERT_EQ(back.size(), small_sweep_records().size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    const sweep::RunRecord& a = small_sweep_records()[i];
    const sweep::RunRecord& b = back[i];
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.failures, b.failures);
    for (std::size_t k = 0; k < a.metrics.size(); ++k)
      EXPECT_TRUE(a.metrics[k] == b.metrics[k] || (std::isnan(a.metrics[k]) && std::isnan(b.metrics[k])));
    EXPECT_EQ(a.plant, b.plant);
    ASSERT_EQ(a.depth.size(), b.depth.size());
    for (std::size_t k = 0; k < a.depth.size(); ++k) EXPECT_EQ(a.depth[k], b.depth[k]);
  }
}

TEST(SweepShards, AMergeRefusesWhatIsNotAllOfOneSweep) {
  testing::TempDir tmp;
  std::vector<std::filesystem::path> dirs;
  write_shards(tmp / "of3", 3, dirs);  // dirs = shard3, shard2, shard1
  const auto message = [](const std::vector<std::filesystem::path>& d) {
    try {
      sweep::read_shards(d);
    } catch (const common::InputError& e) {
      std::string text;
      for (const auto& m : e.messages()) text += m + "\n";
      return text;
    }
    return std::string("no error");
  };
  EXPECT_NE(message({dirs[0], dirs[2]}).find("shards missing: 2"), std::string::npos);
  EXPECT_NE(message({dirs[0], dirs[1], dirs[2], dirs[1]}).find("is given twice"), std::string::npos);
  EXPECT_NE(message({tmp / "of3"}).find("not a sweep shard"), std::string::npos);

  // A shard of another sweep (another seed: another plan).
  sweep::SweepDefinition other = small_sweep();
  other.seed = 5;
  const sweep::ShardSpec first{1, 3};
  sweep::write_sweep_shard(tmp / "other1", sweep::sweep_files(other), first,
                           sweep::run_sweep(other, sweep::shard_indices(other.run_count(), first), 2));
  EXPECT_NE(message({dirs[0], dirs[1], tmp / "other1"}).find("not of one sweep"), std::string::npos);

  // A shard that lost its last run (from both files, so each file is consistent on its own).
  const auto drop_last_lines = [](const std::filesystem::path& file, int lines) {
    std::string text = testing::read_file(file);
    for (int i = 0; i < lines; ++i) text.erase(text.rfind('\n', text.size() - 2) + 1);
    testing::write_file(file, text);
  };
  drop_last_lines(dirs[1] / "runs.csv", 1);
  drop_last_lines(dirs[1] / "traces.csv", 2);
  EXPECT_NE(message(dirs).find("does not hold exactly the runs of shard 2/3"), std::string::npos)
      << message(dirs);
}

}  // namespace
}  // namespace divesim::sim
