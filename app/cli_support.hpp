// What the commands share: exit statuses, how errors become messages, where scenarios are found.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace CLI {
class App;
}

namespace divesim::app {

// The process exit statuses (documented in `divesim --help`).
enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,        // could not finish the work (I/O error while writing, internal error)
  kExitBadInput = 2,       // bad command line, scenario, vehicle or output directory: nothing was run
  kExitIncomplete = 3,     // the simulation stopped early (non-finite state); partial outputs written
  kExitInterrupted = 130,  // SIGINT or SIGTERM (app/interrupt.hpp): outputs so far written, marked incomplete
};

// Thrown by a command to end the process with a status after it has printed its own message.
class Exit : public std::exception {
 public:
  explicit Exit(int status) : status_(status) {}
  int status() const { return status_; }
  const char* what() const noexcept override { return "divesim: exit"; }

 private:
  int status_;
};

// Parses argv and runs the chosen command, turning every error into a message on stderr and an
// exit status: CLI errors and sim::InputError -> 2, sim::OutputError and others -> 1.
int run_cli(CLI::App& app, int argc, char** argv);

// A scenario argument as a path, or as the name of a shipped scenario ("default" ->
// assets/scenarios/default.toml) when no such file exists and it contains no '/'. Throws InputError
// (scenario::resolve_scenario_argument) for a name that is neither, with the closest shipped name.
std::filesystem::path resolve_scenario(const std::string& argument);

// The output directory a command writes to: the -o argument, or out/<name> (name: the scenario's,
// or for a replay the recorded telemetry's) when -o was not given.
std::filesystem::path output_dir(const std::string& option, const std::string& name);
inline constexpr const char* kOutputHelp =
    "output directory (created if missing; default: out/<scenario name>)";

// Prints "divesim COMMAND: message" on stderr and ends the command with kExitBadInput.
[[noreturn]] void bad_input(std::string_view command, const std::string& message);

// A video size, WIDTHxHEIGHT: both even (H.264 in yuv420p), from 64x64 to 7680x4320. Ends `divesim
// COMMAND` with kExitBadInput (bad_input, option --size) for anything else.
struct VideoSize {
  int width, height;
};
VideoSize parse_video_size(std::string_view command, const std::string& text);

// v with a fixed number of decimals for people to read (sign: always print one); "-" when v is not
// finite, and no "-0.000", which says nothing "0.000" does not.
std::string fixed(double v, int decimals, bool sign = false);

}  // namespace divesim::app
