// Runs an executable the way a user's shell would, capturing its exit status and both streams, for the
// tests that drive `divesim` from outside (each test target defines DIVESIM_EXE).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "unit/sim/sim_test_support.hpp"

namespace divesim::testing {

struct CliResult {
  int status = -1;  // the exit status, -1 when the process did not exit normally
  std::string out, err;
};

// Single-quoted for the shell (the tests' arguments hold no single quote).
inline std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  q += s;
  q += '\'';
  return q;
}

// Runs exe with the arguments, its stdout and stderr going to files in dir (read back afterwards).
inline CliResult run_cli(const std::string& exe, const TempDir& dir, const std::vector<std::string>& args) {
  std::string command = shell_quoted(exe);
  for (const auto& a : args) {
    command += ' ';
    command += shell_quoted(a);
  }
  command += " >";
  command += shell_quoted((dir / "stdout").string());
  command += " 2>";
  command += shell_quoted((dir / "stderr").string());
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(dir / "stdout"), read_file(dir / "stderr")};
}

}  // namespace divesim::testing
