// Shared by the sweep tests: the small test sweep (tests/sweep/data/small_sweep.toml) and its runs,
// simulated once per test process.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/definition.hpp"
#include "sweep/run.hpp"

namespace divesim::testing {

inline std::filesystem::path sweep_data(const std::string& name) {
  return std::filesystem::path(DIVESIM_SOURCE_DIR) / "tests" / "sweep" / "data" / name;
}

inline const sweep::SweepDefinition& small_sweep() {
  static const sweep::SweepDefinition def = sweep::load_sweep(sweep_data("small_sweep.toml"));
  return def;
}

inline std::vector<std::int64_t> all_runs(const sweep::SweepDefinition& def) {
  std::vector<std::int64_t> indices;
  for (std::int64_t i = 0; i < def.run_count(); ++i) indices.push_back(i);
  return indices;
}

// Every run of the small sweep, on two threads.
inline const std::vector<sweep::RunRecord>& small_sweep_records() {
  static const std::vector<sweep::RunRecord> records =
      sweep::run_sweep(small_sweep(), all_runs(small_sweep()), 2);
  return records;
}

}  // namespace divesim::testing
