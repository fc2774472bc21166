// The directories a sweep writes (docs/sweeps.md):
//
//   result (a whole sweep, or `divesim sweep merge` of all its shards):
//     plan.toml, cases/<case>.toml, runs.csv, traces.csv, summary.json, summary.csv, envelopes.csv
//   shard K of N (`divesim sweep --shard K/N`):
//     plan.toml, cases/<case>.toml, runs.csv, traces.csv (its runs only), shard.toml
//
// Shard K/N holds the runs i with i % N == K - 1 (strided, so every shard gets a share of every
// controller and costs about the same). A merge checks that the shards are of one sweep (identical
// plan.toml and case files), that K runs through 1..N once, and that every run is there exactly
// once, then writes the result through the same code as a single run: the same bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/plan.hpp"
#include "sweep/run.hpp"

namespace divesim::sweep {

struct ShardSpec {
  std::int64_t index = 1;  // K, 1-based
  std::int64_t count = 1;  // N
};

// "K/N" with 1 <= K <= N; throws std::invalid_argument with the expected form.
ShardSpec parse_shard(std::string_view text);
// The run indices of shard K/N of a sweep with `runs` runs, ascending.
std::vector<std::int64_t> shard_indices(std::int64_t runs, const ShardSpec& shard);

// The plan and resolved case scenarios of a sweep, as written into every result and shard.
struct SweepFiles {
  SweepPlan plan;
  std::vector<std::string> case_ids;    // per case index
  std::vector<std::string> case_texts;  // resolved scenario of each case (sample 0's seed)
};
SweepFiles sweep_files(const SweepDefinition& def);

// records: all runs in index order. Throws OutputError on I/O failure.
void write_sweep_result(const std::filesystem::path& dir, const SweepFiles& files,
                        std::span<const RunRecord> records);
// records: exactly the runs of `shard`, in index order.
void write_sweep_shard(const std::filesystem::path& dir, const SweepFiles& files, const ShardSpec& shard,
                       std::span<const RunRecord> records);

struct MergedSweep {
  SweepFiles files;
  std::vector<RunRecord> records;  // all runs, index order
};
// Reads and checks shard directories (any order). Throws InputError naming the directory and
// what is wrong (another sweep, a shard missing or given twice, a run missing or doubled).
MergedSweep read_shards(const std::vector<std::filesystem::path>& dirs);

}  // namespace divesim::sweep
