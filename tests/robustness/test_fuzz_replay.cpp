// Every fuzz seed and every input a fuzzer ever crashed on, replayed through the fuzz targets'
// checks in the ordinary (and the sanitizer) build: a fixed crash stays fixed without clang.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/input_error.hpp"
#include "fuzz/fuzz_checks.hpp"
#include "scenario/vehicle_file.hpp"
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

TEST(FuzzReplay, TelemetrySeedsAndCrashes) {
  replay(inputs_for("telemetry", {}), fuzz::check_telemetry);
}

// What a check found in text: empty when it passed, else the Finding's text.
template <typename Check>
std::string finding_of(Check check, std::string_view text) {
  try {
    check(text);
  } catch (const fuzz::Finding& f) {
    return f.what;
  }
  return {};
}

// The real checks pass a valid input and a refused one (each shown to be what it is to the reader):
// refusal with InputError is not a finding, and acceptance is not one either.
TEST(FuzzReplay, ChecksPassValidAndRefusedInputs) {
  const std::string valid = testing::read_file(testing::shipped_scenario("default"));
  ASSERT_NO_THROW(fuzz::resolve_scenario(valid));
  EXPECT_EQ(finding_of(fuzz::check_scenario, valid), "");
  EXPECT_THROW(fuzz::resolve_scenario("duration_s = -1\n"), common::InputError);
  EXPECT_EQ(finding_of(fuzz::check_scenario, "duration_s = -1\n"), "");
  const std::string telemetry =
      testing::read_file(fs::path(DIVESIM_SOURCE_DIR) / "tests/fuzz/corpus/telemetry/open_loop.csv");
  ASSERT_NO_THROW(fuzz::rewrite_telemetry(telemetry));
  EXPECT_EQ(finding_of(fuzz::check_telemetry, telemetry), "");
  EXPECT_THROW(fuzz::rewrite_telemetry("not a telemetry file"), common::InputError);
  EXPECT_EQ(finding_of(fuzz::check_telemetry, "not a telemetry file"), "");
}

// The checks themselves can fail: each invariant, given a reader that breaks it, is a finding. So
// the replays above would report a reader that misbehaved on a seed or a saved crash.
TEST(FuzzReplay, ChecksFindReadersThatMisbehave) {
  const std::string scenario = testing::read_file(testing::shipped_scenario("default"));
  // A writer whose resolved copy the reader refuses (a key it does not know) ...
  const auto unreadable = [](std::string_view text) {
    return fuzz::resolve_scenario(text) + "\nunknown_key = 1\n";
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_scenario_with(t, unreadable); }, scenario),
            "an accepted scenario's resolved copy is refused");
  // ... and one whose copy drifts: it prefixes the name at every write.
  const auto drifting = [](std::string_view text) {
    std::string resolved = fuzz::resolve_scenario(text);
    const auto at = resolved.find("\nname = \"");
    if (at != std::string::npos) resolved.insert(at + 9, "copy of ");
    return resolved;
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_scenario_with(t, drifting); }, scenario),
            "an accepted scenario's resolved copy reloads differently");

  // A vehicle loader that lets a negative mass through, and one that lets NaN through.
  const std::string vehicle = testing::read_file(testing::assets_dir() / "vehicles" / "infante.toml");
  const auto negative_mass = [](const fs::path& path) {
    model::VehicleParams p = scenario::load_vehicle(path);
    p.mass = -p.mass;
    return p;
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_vehicle_with(t, negative_mass); }, vehicle),
            "an accepted vehicle's mass matrix is not positive definite");
  const auto nan_mass = [](const fs::path& path) {
    model::VehicleParams p = scenario::load_vehicle(path);
    p.mass = std::nan("");
    return p;
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_vehicle_with(t, nan_mass); }, vehicle),
            "an accepted vehicle has a non-finite mass matrix");

  // Telemetry writers that lose the last row at every write, that cannot write what was read, and
  // whose output the reader refuses.
  const std::string telemetry =
      testing::read_file(fs::path(DIVESIM_SOURCE_DIR) / "tests/fuzz/corpus/telemetry/open_loop.csv");
  const auto lossy = [](std::string_view text) {
    std::string csv = fuzz::rewrite_telemetry(text);
    csv.erase(csv.rfind('\n', csv.size() - 2) + 1);
    return csv;
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_telemetry_with(t, lossy); }, telemetry),
            "telemetry changes in a write-read round trip");
  const auto unwritable = [](std::string_view text) -> std::string {
    fuzz::rewrite_telemetry(text);
    throw std::invalid_argument("cannot write this");
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_telemetry_with(t, unwritable); }, telemetry),
            "accepted telemetry cannot be written back");
  const auto garbling = [](std::string_view text) {
    std::string csv = fuzz::rewrite_telemetry(text);
    csv.insert(csv.begin(), 'x');  // no longer the telemetry header line
    return csv;
  };
  EXPECT_EQ(finding_of([&](std::string_view t) { fuzz::check_telemetry_with(t, garbling); }, telemetry),
            "rewritten telemetry is refused");
}

}  // namespace
}  // namespace divesim
