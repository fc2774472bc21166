// The goldens are what a user gets: `divesim render` itself renders a shipped scenario with waves
// (waves_depth_hold) as PNG frames at the golden size without MSAA, and each of its golden frames is found
// among them, at its own time, within the golden tolerance. The chase frames come from a render that
// simulates; the side and fixed ones from replays of the telemetry.csv it wrote, whose sea comes from the
// scenario.toml beside it. So a command that lost the wave surface, the seabed, the scenario.toml lookup
// or the video clock fails here, not only a change to the renderer. The command is in docs/snapshots.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "common/number_format.hpp"
#include "common/paths.hpp"
#include "frame_artifacts.hpp"
#include "golden_frames.hpp"
#include "render/dive_video.hpp"
#include "snapshot_paths.hpp"
#include "snapshot_run.hpp"

namespace divesim::snapshot {
namespace {

constexpr const char* kScenario = "waves_depth_hold";
// 8 frames per video second put every planned time of this 400 s run (8 sim s per video s) on a frame:
// 15 s is frame 15, 200 s frame 200, 400 s frame 400 (the test checks it); 618 frames in all.
constexpr double kFps = 8.0;

std::filesystem::path frame_file(const std::filesystem::path& dir, std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", k);
  return dir / "frames" / name;
}

TEST(CliFrames, DivesimRenderDrawsTheGoldensOfAShippedScenarioWithWaves) {
  const scenario::Scenario scenario =
      load_snapshot_scenario(common::data_path(std::string("assets/scenarios/") + kScenario + ".toml"));
  const double end = scenario.duration;
  const double speed = render::default_video_speed(end);
  const auto root = artifact_dir("cli_render");
  std::filesystem::remove_all(root);
  const auto simulated = root / "chase";
  for (const FramePlan& plan : frame_plan(end)) {
    const double index = plan.t / speed * kFps;
    ASSERT_EQ(index, std::round(index)) << plan.name << " is not a frame time at " << kFps << " fps";
    const auto k = static_cast<std::size_t>(index);
    // The chase render simulates; the others replay its telemetry.csv and find scenario.toml beside it.
    // A golden before the end is the last frame of a render cut there at the whole run's speed (the same
    // clock: it plays from the start); the one at the end comes from the whole run at the default speed.
    const auto dir = root / render::to_string(plan.camera);
    std::string command = std::string(DIVESIM_EXE) + " render " +
                          (plan.camera == render::CameraMode::chase
                               ? std::string(kScenario)
                               : "--from '" + (simulated / "telemetry.csv").string() + "'") +
                          " -o '" + dir.string() + "' --frames-only --size " + std::to_string(kFrameWidth) +
                          "x" + std::to_string(kFrameHeight) + " --msaa 0 --fps " +
                          common::format_number(kFps) + " --camera " + render::to_string(plan.camera) +
                          " --no-plots -q";
    if (plan.t < end)
      command += " --t1 " + common::format_number(plan.t) + " --speed " + common::format_number(speed);
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const std::size_t frames = k + 1;
    ASSERT_TRUE(std::filesystem::exists(frame_file(dir, k)))
        << command << ": fewer than " << frames << " frames";
    ASSERT_FALSE(std::filesystem::exists(frame_file(dir, frames)))
        << command << ": more than " << frames << " frames";

    // The golden is found among the frames: the closest one is the frame at its time, within tolerance.
    const RgbImage golden = read_png(golden_dir(kScenario) / (plan.name + ".png"));
    std::size_t best = 0, fewest = std::numeric_limits<std::size_t>::max();
    for (std::size_t j = 0; j < frames; ++j) {
      const ImageDiff diff = compare_images(golden, read_png(frame_file(dir, j)), kFrameTolerance);
      if (diff.same_size && diff.differing < fewest) best = j, fewest = diff.differing;
    }
    const RgbImage actual = read_png(frame_file(dir, k));
    const ImageDiff diff = compare_images(golden, actual, kFrameTolerance);
    EXPECT_TRUE(diff.passes(kFrameTolerance))
        << kScenario << ": golden " << plan.name << " differs from frame " << k << " (t = " << plan.t
        << " s) of\n  " << command << "\n"
        << diff.summary(kFrameTolerance) << "; the closest frame is " << best
        << " (t = " << common::format_number(static_cast<double>(best) / kFps * speed) << " s, " << fewest
        << " differing pixels)\n"
        << keep_image_artifacts("cli_render", plan.name, actual, golden, diff);
    EXPECT_EQ(best, k) << kScenario << ": golden " << plan.name << " is closest to frame " << best
                       << ", not to frame " << k << " at its time";
  }
}

}  // namespace
}  // namespace divesim::snapshot
