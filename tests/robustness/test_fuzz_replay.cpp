// Every fuzz seed and every input a fuzzer ever crashed on, replayed through the fuzz targets'
// checks in the ordinary (and the sanitizer) build: a fixed crash stays fixed without clang.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "fuzz/fuzz_checks.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != ".gitkeep") out.push_back(e.path());
  }
  return out;
}

// The seeds from assets/ (what a user starts from), the hand-made corpus and the saved crashes.
std::vector<fs::path> inputs_for(const std::string& target, const fs::path& asset_dir) {
  const fs::path fuzz = fs::path(DIVESIM_SOURCE_DIR) / "tests" / "fuzz";
  std::vector<fs::path> all;
  for (const fs::path& dir : {asset_dir, fuzz / "corpus" / target, fuzz / "regressions" / target}) {
    if (dir.empty()) continue;
    for (const auto& f : files_in(dir)) all.push_back(f);
  }
  return all;
}

template <typename Check>
void replay(const std::vector<fs::path>& inputs, Check check) {
  ASSERT_FALSE(inputs.empty()) << "no seeds found: the replay would prove nothing";
  for (const fs::path& input : inputs) {
    SCOPED_TRACE(input.string());
    const std::string text = testing::read_file(input);
    try {
      check(text);
    } catch (const fuzz::Finding& f) {
      ADD_FAILURE() << f.what;
    }
  }
}

TEST(FuzzReplay, ScenarioSeedsAndCrashes) {
  replay(inputs_for("scenario", testing::assets_dir() / "scenarios"), fuzz::check_scenario);
}

TEST(FuzzReplay, VehicleSeedsAndCrashes) {
  replay(inputs_for("vehicle", testing::assets_dir() / "vehicles"), fuzz::check_vehicle);
}

TEST(FuzzReplay, TelemetrySeedsAndCrashes) { replay(inputs_for("telemetry", {}), fuzz::check_telemetry); }

// The checks themselves can fail: a scenario that loads must survive its round trip, so a valid
// scenario passes and the check does not swallow everything.
TEST(FuzzReplay, ChecksAcceptValidAndRefusedInputsAlike) {
  EXPECT_NO_THROW(fuzz::check_scenario(testing::read_file(testing::shipped_scenario("default"))));
  EXPECT_NO_THROW(fuzz::check_scenario("duration_s = -1\n"));  // refused with InputError: fine
  EXPECT_NO_THROW(fuzz::check_telemetry("not a telemetry file"));
}

}  // namespace
}  // namespace divesim
