// Golden frames of every shipped scenario (320x180, three cameras) rendered through the render module with
// OSMesa, and the determinism contract of the renderer: the same sample gives a byte-identical frame, in
// a fresh renderer and from telemetry read back from its CSV (docs/snapshots.md).
#include <gtest/gtest.h>

#include <sstream>

#include "failure_report.hpp"
#include "frame_artifacts.hpp"
#include "golden_frames.hpp"
#include "scenario_params.hpp"
#include "sim/closed_loop_source.hpp"
#include "snapshot_paths.hpp"
#include "snapshot_run.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::snapshot {
namespace {

class FrameSnapshot : public ::testing::TestWithParam<std::filesystem::path> {};

// One test per scenario: one run, each planned frame compared with its golden, then drawn again in
// the same renderer and from the telemetry as a replay sees it (written to CSV and read back, numbers
// round-trip exactly, with the controller's presentation from the registry, as `divesim render
// --from` fills it): both byte for byte the first.
TEST_P(FrameSnapshot, FramesMatchGoldensAndRedrawByteIdentically) {
  const scenario::Scenario scenario = load_snapshot_scenario(GetParam());
  const auto plans = frame_plan(scenario.duration);
  for (const auto& plan : plans) {
    const auto golden = golden_dir(scenario.name) / (plan.name + ".png");
    ASSERT_TRUE(std::filesystem::exists(golden)) << missing_golden(scenario.name, golden);
  }
  const SnapshotRun run = run_snapshot(scenario);
  std::ostringstream csv;
  telemetry::write_telemetry_csv(run.telemetry, csv);
  telemetry::Telemetry replayed = telemetry::parse_telemetry_csv(csv.str(), scenario.name);
  sim::describe_registered_controller(replayed);
  for (const auto& plan : plans) {
    const auto golden = golden_dir(scenario.name) / (plan.name + ".png");
    const RgbImage expected = read_png(golden);
    const RgbImage actual = render_golden_frame(scenario, run.telemetry, plan);
    ASSERT_EQ(actual.rgb.size(), static_cast<std::size_t>(kFrameWidth * kFrameHeight * 3));
    const ImageDiff diff = compare_images(expected, actual, kFrameTolerance);
    if (!diff.passes(kFrameTolerance)) {
      ADD_FAILURE() << scenario.name << ": frame " << plan.name
                    << " differs from its golden: " << diff.summary(kFrameTolerance) << "\n"
                    << keep_image_artifacts(scenario.name, plan.name, actual, expected, diff)
                    << update_hint();
    }
    const RgbImage again = render_golden_frame(scenario, run.telemetry, plan);
    const RgbImage from_csv = render_golden_frame(scenario, replayed, plan);
    EXPECT_TRUE(actual.rgb == again.rgb) << scenario.name << " " << plan.name << ": a second render differs";
    EXPECT_TRUE(actual.rgb == from_csv.rgb)
        << scenario.name << " " << plan.name << ": the CSV replay differs";
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, FrameSnapshot, ::testing::ValuesIn(scenario_params()), ScenarioParamName());
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FrameSnapshot);

}  // namespace
}  // namespace divesim::snapshot
