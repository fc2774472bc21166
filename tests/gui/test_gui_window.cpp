// `divesim gui --script` end to end in a real GLFW window on a virtual X server (ctest wraps this
// program in xvfb-run): a scripted session changes a gain and the depth reference, and the recorded
// telemetry, the saved scenario (replayed by `divesim run`) and a screenshot of the window are checked.
#include <gtest/gtest.h>
#include <stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "ffprobe.hpp"
#include "image_analysis.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::gui {
namespace {

namespace fs = std::filesystem;
using render::testing::Image;

int run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Image load_png(const fs::path& file) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(file.c_str(), &w, &h, &n, 3);
  if (data == nullptr) throw std::runtime_error("cannot read " + file.string());
  Image image{
      w, h,
      std::vector<std::uint8_t>(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3)};
  stbi_image_free(data);
  return image;
}

struct Region {
  int x0, y0, x1, y1;
};

template <typename Pred>
std::size_t count(const Image& img, Region r, Pred pred) {
  std::size_t n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) n += pred(img.at(x, y)) ? 1U : 0U;
  return n;
}

const telemetry::Sample& at(const telemetry::Telemetry& t, double time) {
  for (const auto& s : t.samples)
    if (std::abs(s.t - time) < 1e-9) return s;
  throw std::out_of_range("no sample at " + std::to_string(time));
}

class GuiWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run)";
    dir_ = fs::temp_directory_path() / ("divesim_gui_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  int gui(const std::string& script_text, const std::string& extra = "",
          const std::string& scenario = "fuzzy_mrac_10m") {
    std::ofstream(dir_ / "session.script") << script_text;
    return run(std::string(DIVESIM_EXE) + " gui " + scenario + " --speed max --script " +
               (dir_ / "session.script").string() + " " + extra + " > " + (dir_ / "stdout.txt").string() +
               " 2> " + (dir_ / "stderr.txt").string());
  }
  fs::path dir_;
};

TEST_F(GuiWindow, ScriptedTuningChangesTheRunAndTheSavedFileReplaysIt) {
  // The scenario dives 5 -> 15 m (nose down). The script speeds up the pitch adaptation before the
  // start and at t = 10 s asks for 2 m: the controller must turn nose up.
  ASSERT_EQ(gui("at 0 set inner.gamma 1.5\n"
                "at 10 set reference.depth 2\n"
                "at 40 screenshot shot.png\n"
                "at 40 save tuned.toml\n"
                "at 40 record session.csv\n"
                "at 40 quit\n"),
            0)
      << read_text(dir_ / "stderr.txt");
  const telemetry::Telemetry session = telemetry::read_telemetry_csv(dir_ / "session.csv");
  ASSERT_GE(session.samples.size(), 401U);
  EXPECT_NEAR(session.samples.back().t, 40.0, 1e-9);
  EXPECT_EQ(session.gains.at("inner.gamma"), 1.5);
  EXPECT_EQ(at(session, 10.0).depth_ref, 15.0);
  EXPECT_EQ(at(session, 10.1).depth_ref, 2.0);
  EXPECT_LT(at(session, 10.0).pitch_cmd, 0.0) << "diving: nose down";
  EXPECT_GT(at(session, 40.0).pitch_cmd, 0.0) << "the new reference above: nose up";

  // The saved file as `divesim run` sees it (shortened to the session: the duration changes no step).
  std::string toml = read_text(dir_ / "tuned.toml");
  EXPECT_NE(toml.find("inner.gamma = 1.5"), std::string::npos) << toml;
  toml = std::regex_replace(toml, std::regex("duration_s = [0-9.e+]+"), "duration_s = 40");
  std::ofstream(dir_ / "tuned40.toml") << toml;
  ASSERT_EQ(run(std::string(DIVESIM_EXE) + " run " + (dir_ / "tuned40.toml").string() + " -o " +
                (dir_ / "replay").string() + " --quiet > /dev/null 2>&1"),
            0);
  const telemetry::Telemetry replay = telemetry::read_telemetry_csv(dir_ / "replay" / "telemetry.csv");
  ASSERT_EQ(replay.samples.size(), session.samples.size());
  for (std::size_t i = 0; i < replay.samples.size(); ++i) {
    ASSERT_EQ(replay.samples[i].z, session.samples[i].z) << "t = " << replay.samples[i].t;
    ASSERT_EQ(replay.samples[i].stern_cmd, session.samples[i].stern_cmd) << "t = " << replay.samples[i].t;
    ASSERT_EQ(replay.samples[i].signals, session.samples[i].signals) << "t = " << replay.samples[i].t;
  }

  // The screenshot: the 3D view top left shows the yellow hull in blue water, the panel on the right is
  // ImGui's dark window with text, and the depth chart below the view draws its blue depth line.
  const Image shot = load_png(dir_ / "shot.png");
  ASSERT_EQ(shot.width, 1280);
  ASSERT_EQ(shot.height, 720);
  const Region view{0, 0, 900, 450}, panel{900, 0, 1280, 720};
  EXPECT_GT(count(shot, view, render::testing::is_hull_colour), 2000U) << "the vehicle is in the view";
  EXPECT_EQ(count(shot, panel, render::testing::is_hull_colour), 0U);
  const auto watery = [](const std::uint8_t* p) { return p[2] > p[0] + 20; };
  EXPECT_GT(count(shot, view, watery), 900U * 450U / 2U) << "most of the view is water";
  const auto dark = [](const std::uint8_t* p) { return p[0] < 40 && p[1] < 40 && p[2] < 45; };
  const auto bright = [](const std::uint8_t* p) { return p[0] > 180 && p[1] > 180 && p[2] > 180; };
  EXPECT_GT(count(shot, panel, dark), 380U * 720U / 2U) << "the panel is ImGui's dark window";
  EXPECT_GT(count(shot, panel, bright), 1500U) << "with text on it";
  const auto depth_line = [](const std::uint8_t* p) {
    return std::abs(p[0] - 90) < 30 && std::abs(p[1] - 170) < 30 && p[2] > 220;
  };
  EXPECT_GT(count(shot, Region{0, 450, 450, 585}, depth_line), 100U) << "the depth chart shows the depth";
}

TEST_F(GuiWindow, InjectedClickOnPauseStopsTheRun) {
  // Pause sits at the top of the side panel; a click injected through ImGui's IO presses it, after
  // which the run stands and the remaining actions run at once, at the time of the click.
  ASSERT_EQ(gui("at 3 click 946 60\n"
                "at 20 record session.csv\n"
                "at 20 screenshot paused.png\n"
                "at 20 quit\n"),
            0)
      << read_text(dir_ / "stderr.txt");
  const telemetry::Telemetry session = telemetry::read_telemetry_csv(dir_ / "session.csv");
  EXPECT_NEAR(session.samples.back().t, 3.0, 0.051) << "paused at the click";
}

TEST_F(GuiWindow, AFlagParameterIsACheckboxThatAClickTurnsOff) {
  // In a 1280 x 1200 window the whole parameter list fits; inner.freeze_when_saturated (a flag, on by
  // default) is a checkbox at (918, 808). Clicking it switches the MIT rule's anti-windup off.
  ASSERT_EQ(gui("at 1 click 918 808\n"
                "at 2 save tuned.toml\n"
                "at 2 screenshot flags.png\n"
                "at 2 quit\n",
                "--size 1280x1200"),
            0)
      << read_text(dir_ / "stderr.txt");
  const std::string toml = read_text(dir_ / "tuned.toml");
  EXPECT_NE(toml.find("inner.freeze_when_saturated = 0\n"), std::string::npos) << toml;
  EXPECT_EQ(toml.find("inner.schedule_theta_max = 0"), std::string::npos)
      << "the checkbox below is left alone";
}

TEST_F(GuiWindow, TheOutcomeOfAnActionShowsUnderTheRunControls) {
  // fuzzy_mrac's parameter list runs past the bottom of a 720 px panel: a message at the end of the
  // panel is never seen. It belongs under the run controls, in the panel's light-blue message colour.
  ASSERT_EQ(gui("at 2 screenshot before.png\n"
                "at 2 record session.csv\n"
                "at 2 screenshot after.png\n"
                "at 2 quit\n"),
            0)
      << read_text(dir_ / "stderr.txt");
  const Region under_run_controls{900, 92, 1280, 125};
  const auto message = [](const std::uint8_t* p) {
    return p[0] > 100 && p[0] < 190 && p[1] > 190 && p[2] > 230;
  };
  EXPECT_EQ(count(load_png(dir_ / "before.png"), under_run_controls, message), 0U) << "nothing done yet";
  EXPECT_GT(count(load_png(dir_ / "after.png"), under_run_controls, message), 60U)
      << "'recorded 21 samples to ...'";
}

TEST_F(GuiWindow, TheSpeedHoldSectionOpensOnTheRpmHoldsParametersAndSignals) {
  // REMUS 100 holds its speed with the rpm PI. The "Speed hold (propeller rpm)" header sits under the
  // Reference section, closed (y = 204 once the status line says "screenshot ..."); a click opens it
  // over where the controller's sliders were: a column of numbers (K_p_rpm 300, ..., rpm_max 1525,
  // then the signals) instead of slider frames.
  ASSERT_EQ(gui("at 0.5 screenshot closed.png\n"
                "at 1 click 1000 204\n"
                "at 2 screenshot open.png\n"
                "at 2 quit\n",
                "", "remus_pid_10m"),
            0)
      << read_text(dir_ / "stderr.txt");
  const Region values{1060, 255, 1160, 465};  // the middle column of the panel below the header
  const auto slider_frame = [](const std::uint8_t* p) {
    return std::abs(p[0] - 29) < 6 && std::abs(p[1] - 47) < 6 && std::abs(p[2] - 73) < 6;
  };
  const auto bright = [](const std::uint8_t* p) { return p[0] > 180 && p[1] > 180 && p[2] > 180; };
  const Image closed = load_png(dir_ / "closed.png");
  const Image open = load_png(dir_ / "open.png");
  EXPECT_GT(count(closed, values, slider_frame), 5000U) << "closed: the controller's sliders";
  EXPECT_LT(count(closed, values, bright), 50U);
  EXPECT_LT(count(open, values, slider_frame), 100U) << "open: the speed hold's table";
  EXPECT_GT(count(open, values, bright), 400U) << "its values, one row each";
}

TEST_F(GuiWindow, VideoRendersTheSessionSoFar) {
  // 3 s of the session at the video's 30 frames/s, both ends included: 91 frames of 1280x720 H.264.
  ASSERT_EQ(gui("at 3 video session.mp4\nat 3 quit\n"), 0) << read_text(dir_ / "stderr.txt");
  const render::testing::VideoFacts video = render::testing::probe(dir_ / "session.mp4");
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width, 1280);
  EXPECT_EQ(video.height, 720);
  EXPECT_EQ(video.frames, 91);
}

TEST_F(GuiWindow, ScriptErrorsAreReportedWithTheirLine) {
  EXPECT_EQ(gui("at 0 speed max\nat 1 set inner.no_such_gain 2\nat 2 quit\n"), 2);
  const std::string err = read_text(dir_ / "stderr.txt");
  EXPECT_NE(err.find("script line 2"), std::string::npos) << err;
  EXPECT_NE(err.find("no_such_gain"), std::string::npos) << err;
}

TEST_F(GuiWindow, WithoutADisplayItSaysSoAndPointsToRender) {
  const int status = run("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(DIVESIM_EXE) +
                         " gui fuzzy_mrac_10m 2> " + (dir_ / "stderr.txt").string());
  EXPECT_EQ(status, 1);
  const std::string err = read_text(dir_ / "stderr.txt");
  EXPECT_NE(err.find("no display"), std::string::npos) << err;
  EXPECT_NE(err.find("divesim render"), std::string::npos) << err;
}

}  // namespace
}  // namespace divesim::gui
