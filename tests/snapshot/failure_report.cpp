#include "failure_report.hpp"

#include "common/atomic_file.hpp"
#include "snapshot_paths.hpp"

namespace divesim::snapshot {

std::string keep_text_artifacts(const std::string& scenario, const std::string& stem, const std::string& ext,
                                const std::string& actual, const std::string& diff,
                                const std::filesystem::path& golden) {
  const auto dir = artifact_dir(scenario);
  const auto actual_file = dir / (stem + ".actual" + ext);
  const auto expected_file = dir / (stem + ".expected" + ext);
  const auto diff_file = dir / (stem + ".diff" + ext);
  common::write_atomically(actual_file, actual);
  common::write_atomically(diff_file, diff);
  std::filesystem::copy_file(golden, expected_file, std::filesystem::copy_options::overwrite_existing);
  return "  actual   " + actual_file.string() + "\n  expected " + expected_file.string() + "\n  diff     " +
         diff_file.string() + "\n";
}

std::string update_hint() {
  return "If the change is intended, update the goldens (and review `git diff tests/snapshot/golden`) "
         "with:\n  " +
         update_command() + "\n";
}

std::string missing_golden(const std::string& scenario, const std::filesystem::path& file) {
  return "scenario '" + scenario + "' has no golden " + file.string() +
         "\nA new scenario needs its goldens; create them with:\n  " + update_command() + "\n";
}

}  // namespace divesim::snapshot
