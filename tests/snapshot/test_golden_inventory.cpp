// The goldens and the shipped scenarios stay in step: every scenario in assets/scenarios (globbed now, not
// at build time) has all its golden files, and no golden is left for a scenario that no longer ships. A
// missing golden fails with the command that creates it; it never passes silently.
#include <gtest/gtest.h>

#include <algorithm>

#include "failure_report.hpp"
#include "snapshot_paths.hpp"
#include "snapshot_run.hpp"
#if DIVESIM_SNAPSHOT_FRAMES
#include "golden_frames.hpp"
#endif

namespace divesim::snapshot {
namespace {

// Each golden file stays small enough to review in a diff and to keep in git.
constexpr std::uintmax_t kMaxGoldenBytes = 128 * 1024;

std::vector<std::string> expected_files(const std::filesystem::path& scenario_file) {
  std::vector<std::string> files{"telemetry.csv", "metrics.csv"};
#if DIVESIM_SNAPSHOT_FRAMES
  for (const auto& plan : frame_plan(load_snapshot_scenario(scenario_file).duration))
    files.push_back(plan.name + ".png");
#else
  (void)scenario_file;
#endif
  return files;
}

TEST(GoldenInventory, TheShippedScenariosAreFound) {
  // The per-scenario tests are instantiated from this glob; an empty one would make them vanish.
  EXPECT_FALSE(shipped_scenarios().empty()) << "no assets/scenarios/*.toml under the data root";
}

TEST(GoldenInventory, EveryShippedScenarioHasAllItsGoldens) {
  for (const auto& file : shipped_scenarios()) {
    const std::string name = load_snapshot_scenario(file).name;
    EXPECT_EQ(name, file.stem().string())
        << file << ": goldens are kept by scenario name, which must be the file's stem";
    for (const auto& golden : expected_files(file)) {
      const auto path = golden_dir(name) / golden;
      EXPECT_TRUE(std::filesystem::exists(path)) << missing_golden(name, path);
    }
  }
}

TEST(GoldenInventory, NoGoldenOutlivesItsScenario) {
  std::vector<std::string> shipped;
  for (const auto& file : shipped_scenarios()) shipped.push_back(file.stem().string());
  for (const auto& name : golden_scenarios()) {
    EXPECT_NE(std::find(shipped.begin(), shipped.end(), name), shipped.end())
        << "golden " << golden_dir(name) << " belongs to no scenario in assets/scenarios; remove it with:\n  "
        << update_command();
  }
}

TEST(GoldenInventory, GoldenFilesStaySmall) {
  for (const auto& name : golden_scenarios()) {
    for (const auto& entry : std::filesystem::directory_iterator(golden_dir(name))) {
      EXPECT_LE(entry.file_size(), kMaxGoldenBytes) << entry.path();
    }
  }
}

}  // namespace
}  // namespace divesim::snapshot
