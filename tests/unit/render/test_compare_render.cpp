// `divesim compare SCENARIO --controllers a,b,c --render` as a user runs it, on a 5 s dive in a small
// frame: one H.264 MP4 of the asked size and frame count whose frames show one vehicle per controller
// in its paint, the overlaid figures beside it, bad video options refused before anything is run, and
// a SIGTERM while rendering leaving a valid, shorter video under the final name and no temporary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <string>
#include <vector>

#include "ffprobe.hpp"
#include "image_analysis.hpp"
#include "render/dive_video.hpp"
#include "render/fleet.hpp"
#include "support/cli_run.hpp"

namespace divesim {
namespace {

namespace fs = std::filesystem;

constexpr double kDuration = 5.0;  // [s] of dive
constexpr int kWidth = 384, kHeight = 216;

// backstepping_3m cut to a few seconds on the RK4 plant: the three runs simulate in a blink.
std::string short_dive(const divesim::testing::TempDir& dir, int duration_s = 5) {
  const auto path = dir / "short_dive.toml";
  divesim::testing::write_file(
      path, "name = \"short_dive\"\nduration_s = " + std::to_string(duration_s) +
                "\nseed = 1\n[vehicle]\nfile = \"" +
                (divesim::testing::assets_dir() / "vehicles/infante.toml").string() +
                "\"\ngravity_m_s2 = 9.80\n[physics]\nplant = \"rk4\"\nstep_s = 0.01\ncontrol_rate_hz = 50\n"
                "output_rate_hz = 10\n[initial]\nposition_m = [0, 0, 10]\nvelocity_m_s = [0.5, 0, 0]\n"
                "[control]\ncontroller = \"backstepping\"\n[reference]\nspeed_m_s = 0.5\n"
                "[[reference.depth]]\nt_s = 0\ndepth_m = 13.0\n");
  return path.string();
}

// Frame n of the video as a PNG, decoded by Debian's ffmpeg (what a player shows).
render::testing::Image decoded_frame(const fs::path& video, int n, const fs::path& png) {
  const std::string command = "ffmpeg -v error -y -i " + divesim::testing::shell_quoted(video.string()) +
                              " -vf 'select=eq(n\\," + std::to_string(n) + ")' -frames:v 1 " +
                              divesim::testing::shell_quoted(png.string());
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return render::testing::read_png(png);
}

TEST(CompareRender, OneVideoWithEveryControllersVehicleAndTheOverlaidFigures) {
  const divesim::testing::TempDir dir;
  const fs::path out = dir / "cmp";
  const auto result =
      divesim::testing::run_cli(DIVESIM_EXE, dir,
                                {"compare", short_dive(dir), "--controllers", "backstepping,pid,fuzzy_mrac",
                                 "--render", "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight),
                                 "--fps", "10", "--speed", "1", "-q", "-o", out.string()});
  ASSERT_EQ(result.status, 0) << result.err;
  for (const char* name : {"backstepping", "pid", "fuzzy_mrac"})
    EXPECT_TRUE(fs::exists(out / name / "telemetry.csv")) << name;

  const fs::path video = out / "compare.mp4";
  const auto facts = render::testing::probe(video);
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.pix_fmt, "yuv420p");
  EXPECT_EQ(facts.width, kWidth);
  EXPECT_EQ(facts.height, kHeight);
  EXPECT_EQ(facts.frames, static_cast<long>(render::frame_count(kDuration, 1.0, 10.0)));

  // A frame before the results table: three vehicles, each in its paint, and no fourth. The scene
  // between the comparison panel and the chart strip, right of the depth ruler.
  const auto frame = decoded_frame(video, 20, dir / "frame20.png");
  ASSERT_EQ(frame.width, kWidth);
  for (std::size_t k = 0; k < 4; ++k) {
    const Eigen::Vector3f c = render::fleet_colour(k);
    const float paint[3] = {c.x(), c.y(), c.z()};
    const auto found =
        render::testing::paint_pixels(frame, paint, kWidth / 4, kHeight * 3 / 10, kWidth, kHeight * 2 / 3);
    if (k < 3) {
      EXPECT_GT(found.pixels, 100U) << "controller " << k << "'s vehicle in its paint";
    } else {
      EXPECT_LT(found.pixels, 5U) << "a fourth vehicle";
    }
  }

  for (const char* figure : {"compare_depth.png", "compare_pitch.png", "compare_stern_plane.png",
                             "compare_heave_rate.png", "compare_speed.png"}) {
    const auto image = render::testing::read_png(out / figure);
    EXPECT_EQ(image.width, 1600) << figure;
  }
  // Only final names: no temporary of the video or the figures is left behind.
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(CompareRender, BadVideoOptionsAreRefusedBeforeAnythingRuns) {
  const divesim::testing::TempDir dir;
  const std::string scenario = short_dive(dir);
  const fs::path out = dir / "cmp";
  const std::vector<std::vector<std::string>> bad{
      {"--render", "--camera", "above"}, {"--render", "--size", "321x200"}, {"--render", "--fps", "0"}};
  for (const auto& options : bad) {
    std::vector<std::string> args{"compare",          scenario, "--controllers",
                                  "backstepping,pid", "-o",     out.string()};
    args.insert(args.end(), options.begin(), options.end());
    const auto result = divesim::testing::run_cli(DIVESIM_EXE, dir, args);
    EXPECT_EQ(result.status, 2) << options[1] << ": " << result.err;
    EXPECT_NE(result.err.find(options[1]), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(out)) << options[1];
  }
  // A video option without --render is a mistake, not silently ignored.
  const auto result = divesim::testing::run_cli(
      DIVESIM_EXE, dir,
      {"compare", scenario, "--controllers", "pid", "--size", "320x180", "-o", out.string()});
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CompareRender, InterruptedWhileRenderingLeavesAValidShorterVideoAndNoTemporary) {
  const divesim::testing::TempDir dir;
  const fs::path out = dir / "cmp";
  // 120 s at --speed 1 and 10 fps: 1201 frames, far more than a second of work. SIGTERM (a background job of
  // a non-interactive shell ignores SIGINT) once the video's temporary exists and a second has been rendered
  // into it.
  const std::string command =
      divesim::testing::shell_quoted(DIVESIM_EXE) + " compare " + short_dive(dir, 120) +
      " --controllers backstepping,pid --render --size 320x180 --fps 10 --speed 1 -q -o " +
      divesim::testing::shell_quoted(out.string()) + " >" +
      divesim::testing::shell_quoted((dir / "stdout").string()) + " 2>" +
      divesim::testing::shell_quoted((dir / "stderr").string()) + " & pid=$!; for i in $(seq 1200); do ls " +
      divesim::testing::shell_quoted(out.string()) +
      "/.compare.tmp-*.mp4 >/dev/null 2>&1 && break; sleep 0.1; done; sleep 1; kill -TERM $pid; wait $pid; "
      "exit $?";
  const int raw = std::system(command.c_str());
  const std::string err = divesim::testing::read_file(dir / "stderr");
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 130) << err;
  EXPECT_NE(err.find("interrupted by SIGTERM"), std::string::npos) << err;
  const auto facts = render::testing::probe(out / "compare.mp4");
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_GT(facts.frames, 0);
  EXPECT_LT(facts.frames, static_cast<long>(render::frame_count(120.0, 1.0, 10.0)));
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace divesim
