#include "app/cli_support.hpp"

#include <CLI/CLI.hpp>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <regex>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "scenario/shipped_scenarios.hpp"

namespace divesim::app {

int run_cli(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return kExitOk;
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "divesim: " << e.what() << "\n(see divesim --help)\n";
    return kExitBadInput;
  } catch (const Exit& e) {
    return e.status();
  } catch (const common::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const common::OutputError& e) {
    std::cerr << "divesim: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "divesim: internal error: " << e.what() << "\n";
    return kExitFailure;
  }
}

std::filesystem::path output_dir(const std::string& option, const std::string& name) {
  if (!option.empty()) return option;
  // One folder under out/ whatever the name holds: only letters, digits, '.', '-' and '_' are kept.
  std::string folder;
  for (const char c : name)
    folder += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  if (folder.empty() || folder == "." || folder == "..") folder = "run";
  return std::filesystem::path("out") / folder;
}

std::filesystem::path resolve_scenario(const std::string& argument) {
  return scenario::resolve_scenario_argument(argument);
}

void bad_input(std::string_view command, const std::string& message) {
  std::cerr << "divesim " << command << ": " << message << "\n";
  throw Exit(kExitBadInput);
}

VideoSize parse_video_size(std::string_view command, const std::string& text) {
  static const std::regex pattern(R"(^([0-9]{2,5})x([0-9]{2,5})$)");
  std::smatch match;
  if (!std::regex_match(text, match, pattern))
    bad_input(command, "--size: expected WIDTHxHEIGHT such as 1280x720, got '" + text + "'");
  const VideoSize size{std::stoi(match[1]), std::stoi(match[2])};
  if (size.width < 64 || size.height < 64 || size.width > 7680 || size.height > 4320) {
    bad_input(command, "--size: expected 64x64 to 7680x4320, got " + text);
  }
  if (size.width % 2 != 0 || size.height % 2 != 0)
    bad_input(command, "--size: H.264 in yuv420p needs even sizes, got " + text);
  return size;
}

std::string fixed(double v, int decimals, bool sign) {
  if (!std::isfinite(v)) return "-";
  const double shown = std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v;
  char buf[64];
  std::snprintf(buf, sizeof buf, sign ? "%+.*f" : "%.*f", decimals, shown);
  return buf;
}

}  // namespace divesim::app
