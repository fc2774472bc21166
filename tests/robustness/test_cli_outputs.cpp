// The divesim executable under the conditions a real run meets: SIGINT/SIGTERM in the middle
// (outputs so far written, marked incomplete, exit 130), a file system that refuses the writes
// (an error, no partial final file, no temporaries left), bad command lines (exit 2, nothing written).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

namespace fs = std::filesystem;

struct Child {
  pid_t pid = -1;
};

// Starts divesim with args, stdout and stderr to files in dir; limit_file_bytes > 0 caps the size
// of any file it writes (RLIMIT_FSIZE, with SIGXFSZ ignored: a write past it fails with EFBIG, as
// on a full disk).
Child start(const testing::TempDir& dir, const std::vector<std::string>& args, rlim_t limit_file_bytes = 0) {
  std::vector<std::string> argv_text{DIVESIM_EXE};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  const std::string cwd = dir.path().string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // In the test's folder, so an output written by default (out/<name>) lands where it is checked.
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, STDOUT_FILENO);
    ::dup2(e, STDERR_FILENO);
    if (limit_file_bytes > 0) {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{limit_file_bytes, limit_file_bytes};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return {pid};
}

int wait_status(const Child& c) {
  int raw = 0;
  ::waitpid(c.pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 1000 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
}

// True once the process has a handler installed for sig (the SigCgt mask of /proc/<pid>/status):
// the signal is then sent at a well-defined point instead of after a guessed delay.
bool catches(pid_t pid, int sig) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1u;
  }
  return false;
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> hidden;
  if (!fs::exists(dir)) return hidden;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().front() == '.') hidden.push_back(e.path().filename().string());
  }
  return hidden;
}

// A run long enough (a simulated day on the RK4 plant) that the signal always comes in the middle.
std::string long_scenario(const testing::TempDir& dir) {
  const auto path = dir / "long.toml";
  testing::write_file(path,
                      "name = \"long\"\nduration_s = 86400\n[vehicle]\nfile = \"" +
                          (testing::assets_dir() / "vehicles/infante.toml").string() +
                          "\"\ngravity_m_s2 = 9.80\n[physics]\nplant = \"rk4\"\nstep_s = 0.01\n"
                          "control_rate_hz = 10\noutput_rate_hz = 1\n[initial]\nposition_m = [0, 0, 50]\n"
                          "velocity_m_s = [0.5, 0, 0]\n[[schedule]]\nt_s = 0\nthrust_N = 8.85\n");
  return path.string();
}

void expect_interrupted_cleanly(int sig, const std::string& name) {
  testing::TempDir dir;
  const fs::path out = dir / "out";
  const Child child = start(dir, {"run", long_scenario(dir), "-o", out.string(), "-q"});
  for (int i = 0; i < 2000 && !catches(child.pid, sig); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(catches(child.pid, sig)) << "divesim never installed its " << name << " handler";
  ::kill(child.pid, sig);
  EXPECT_EQ(wait_status(child), 130) << testing::read_file(dir / "stderr");
  const std::string err = testing::read_file(dir / "stderr");
  EXPECT_NE(err.find("interrupted by " + name + " at t = "), std::string::npos) << err;
  // Complete files under their final names, the telemetry readable and marked as cut short.
  const telemetry::Telemetry t = telemetry::read_telemetry_csv(out / "telemetry.csv");
  EXPECT_FALSE(t.complete);
  EXPECT_EQ(t.stop_reason.rfind("interrupted by " + name + " at t = ", 0), 0u) << t.stop_reason;
  EXPECT_GE(t.samples.size(), 1u);
  EXPECT_LT(t.samples.back().t, 86400.0);
  EXPECT_TRUE(fs::exists(out / "scenario.toml"));
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_TRUE(leftovers(out).empty());
}

TEST(CliOutputs, SigintEndsTheRunWithCompleteFilesAndExit130) {
  expect_interrupted_cleanly(SIGINT, "SIGINT");
}
TEST(CliOutputs, SigtermEndsTheRunWithCompleteFilesAndExit130) {
  expect_interrupted_cleanly(SIGTERM, "SIGTERM");
}

TEST(CliOutputs, AFullDiskIsAnErrorAndLeavesNoPartialFile) {
  testing::TempDir dir;
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // neutral_hold's telemetry is far beyond 16 KiB; the scenario copy and the probe fit.
  const Child child = start(dir, {"run", "neutral_hold", "-o", out.string(), "-q"}, 16 * 1024);
  EXPECT_EQ(wait_status(child), 1);
  const std::string err = testing::read_file(dir / "stderr");
  EXPECT_NE(err.find("cannot write '" + (out / ".telemetry.tmp-").string()), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
  EXPECT_TRUE(leftovers(out).empty()) << leftovers(out).front();
}

TEST(CliOutputs, WithoutAnOutputDirectoryARunGoesToOutSlashTheScenarioName) {
  testing::TempDir dir;
  testing::write_file(dir / "my run.toml",
                      "name = \"a/b..c\"\nduration_s = 1\n[initial]\nposition_m = [0, 0, 20]\n"
                      "velocity_m_s = [0.5, 0, 0]\n[[schedule]]\nt_s = 0\nthrust_N = 8.85\n");
  EXPECT_EQ(wait_status(start(dir, {"run", "neutral_hold", "-q"})), 0) << testing::read_file(dir / "stderr");
  EXPECT_TRUE(fs::exists(dir / "out" / "neutral_hold" / "metrics.json"));
  // A name that is not a plain file name still gives one folder under out/.
  EXPECT_EQ(wait_status(start(dir, {"run", (dir / "my run.toml").string(), "-q"})), 0)
      << testing::read_file(dir / "stderr");
  EXPECT_TRUE(fs::exists(dir / "out" / "a_b..c" / "telemetry.csv"));
}

TEST(CliOutputs, BadCommandLinesExitTwoAndWriteNothing) {
  const std::vector<std::vector<std::string>> lines = {
      {"run"},                                          // no scenario
      {"run", "neutral_hold", "-o"},                    // option without its value
      {"run", "neutral_hold", "-o", "OUT", "--bogus"},  // unknown option
      {"runn", "neutral_hold", "-o", "OUT"},            // unknown command
      {"run", "no_such_scenario", "-o", "OUT"},         // neither a file nor a shipped name
  };
  for (const auto& line : lines) {
    testing::TempDir dir;
    std::vector<std::string> args;
    for (const auto& a : line) args.push_back(a == "OUT" ? (dir / "out").string() : a);
    SCOPED_TRACE(args.size() > 1 ? args[0] + " " + args[1] : args[0]);
    EXPECT_EQ(wait_status(start(dir, args)), 2) << testing::read_file(dir / "stderr");
    EXPECT_FALSE(fs::exists(dir / "out"));
    EXPECT_FALSE(testing::read_file(dir / "stderr").empty());
  }
}

}  // namespace
}  // namespace divesim
