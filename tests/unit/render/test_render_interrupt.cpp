// SIGINT and SIGTERM while `divesim render` encodes a video, sent as a terminal's Ctrl-C is (to the
// whole process group, so ffmpeg would get it too): the video ends at the next frame and is a valid,
// shorter MP4; telemetry.csv ends there too, marked complete: false; exit 130; no temporaries left.
// A second signal ends at once: whatever is under a final name is then still complete.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ffprobe.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

namespace fs = std::filesystem;

constexpr double kDuration = 300.0;  // [s] at --speed 1 and 30 fps: 9001 frames, minutes of work
constexpr long kPlannedFrames = 9001;

// An open-loop RK4 run: simulated in a fraction of a second, so the signal lands while rendering.
std::string scenario(const divesim::testing::TempDir& dir) {
  const auto path = dir / "cruise.toml";
  divesim::testing::write_file(
      path, "name = \"cruise\"\nduration_s = 300\n[vehicle]\nfile = \"" +
                (divesim::testing::assets_dir() / "vehicles/infante.toml").string() +
                "\"\ngravity_m_s2 = 9.80\n[physics]\nplant = \"rk4\"\nstep_s = 0.01\ncontrol_rate_hz = 10\n"
                "output_rate_hz = 10\n[initial]\nposition_m = [0, 0, 8]\nvelocity_m_s = [0.5, 0, 0]\n"
                "[[schedule]]\nt_s = 0\nthrust_N = 8.85\n");
  return path.string();
}

// divesim in a process group of its own (as a shell job), output to files in dir.
pid_t start(const divesim::testing::TempDir& dir, const std::vector<std::string>& args) {
  std::vector<std::string> argv_text{DIVESIM_EXE};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, STDOUT_FILENO);
    ::dup2(e, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here, so the group exists before the first kill below
  return pid;
}

int wait_status(pid_t pid) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 1000 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
}

std::vector<std::string> hidden_files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().front() == '.') names.push_back(e.path().filename().string());
  }
  return names;
}

// The encoder's temporary video beside dive.mp4, once ffmpeg has created it.
std::optional<fs::path> encoding_file(const fs::path& out) {
  if (!fs::exists(out)) return std::nullopt;
  for (const auto& name : hidden_files(out)) {
    if (name.rfind(".dive.tmp-", 0) == 0) return out / name;
  }
  return std::nullopt;
}

// Polls every 10 ms until ready() or 30 s have passed (a divesim that never gets there fails the
// test rather than hanging it).
template <typename Ready>
bool wait_until(Ready ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ready();
}

// Frames are being rendered and encoded: the temporary video exists.
bool wait_for_encoding(const fs::path& out) {
  return wait_until([&] { return encoding_file(out).has_value(); });
}

// Some frames are in the video: with --frames, divesim hands each frame to the encoder and then to a
// PNG writer thread, so the second PNG on disk means the encoder has had at least two frames.
bool wait_for_frames_in_video(const fs::path& out) {
  return wait_until([&] { return fs::exists(out / "frames" / "frame_00001.png"); });
}

void expect_clean_stop(int sig, const std::string& name) {
  divesim::testing::TempDir dir;
  const fs::path out = dir / "out";
  const pid_t pid = start(dir, {"render", scenario(dir), "-o", out.string(), "--size", "320x180", "--speed",
                                "1", "--no-plots", "--frames", "-q"});
  ASSERT_TRUE(wait_for_encoding(out)) << divesim::testing::read_file(dir / "stderr");
  ASSERT_TRUE(wait_for_frames_in_video(out)) << divesim::testing::read_file(dir / "stderr");
  ASSERT_EQ(::kill(-pid, sig), 0);
  ASSERT_EQ(wait_status(pid), 130) << divesim::testing::read_file(dir / "stderr");
  const std::string err = divesim::testing::read_file(dir / "stderr");
  EXPECT_NE(err.find("interrupted by " + name + ": the video ends at t = "), std::string::npos) << err;

  const render::testing::VideoFacts video = render::testing::probe(out / "dive.mp4");
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.width, 320);
  EXPECT_GT(video.frames, 1);
  EXPECT_LT(video.frames, kPlannedFrames);

  const telemetry::Telemetry t = telemetry::read_telemetry_csv(out / "telemetry.csv");
  EXPECT_FALSE(t.complete);
  EXPECT_EQ(t.stop_reason.rfind("interrupted by " + name + " at t = ", 0), 0U) << t.stop_reason;
  ASSERT_FALSE(t.samples.empty());
  // The telemetry ends with the video: its last frame shows sim time (frames - 1) / 30 s.
  const double video_end = static_cast<double>(video.frames - 1) / 30.0;
  EXPECT_LE(t.samples.back().t, video_end + 1e-9);
  EXPECT_GT(t.samples.back().t, video_end - 0.1 - 1e-9);  // 10 Hz telemetry
  EXPECT_LT(t.samples.back().t, kDuration);
  EXPECT_TRUE(hidden_files(out).empty()) << hidden_files(out).front();
}

TEST(RenderInterrupt, SigintFinishesAShorterValidVideoAndExits130) {
  expect_clean_stop(SIGINT, "SIGINT");
}
TEST(RenderInterrupt, SigtermFinishesAShorterValidVideoAndExits130) {
  expect_clean_stop(SIGTERM, "SIGTERM");
}

TEST(RenderInterrupt, ASecondSignalEndsAtOnceLeavingOnlyCompleteFiles) {
  divesim::testing::TempDir dir;
  const fs::path out = dir / "out";
  const pid_t pid = start(dir, {"render", scenario(dir), "-o", out.string(), "--size", "320x180", "--speed",
                                "1", "--no-plots", "-q"});
  ASSERT_TRUE(wait_for_encoding(out));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const int status = wait_status(pid);
  // Either the second signal came while the outputs were written (killed by it) or after (exit 130);
  // in both cases nothing under a final name is partial.
  EXPECT_TRUE(status == 130 || status == 1000 + SIGINT) << status;
  if (fs::exists(out / "dive.mp4")) {
    EXPECT_GT(render::testing::probe(out / "dive.mp4").frames, 0);
  }
  // The telemetry of the simulation was complete before rendering began; a cut one replaces it whole.
  EXPECT_NO_THROW(telemetry::read_telemetry_csv(out / "telemetry.csv"));
}

}  // namespace
}  // namespace divesim
