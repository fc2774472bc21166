#include "scenario/shipped_scenarios.hpp"

#include <algorithm>
#include <stdexcept>
#include <system_error>

#include "common/input_error.hpp"
#include "common/paths.hpp"
#include "common/suggest.hpp"

namespace divesim::scenario {

std::vector<std::filesystem::path> shipped_scenarios() {
  std::filesystem::path dir;
  try {
    dir = common::data_path("assets/scenarios");
  } catch (const std::runtime_error&) {
    return {};
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path resolve_scenario_argument(const std::string& argument) {
  const std::filesystem::path p(argument);
  std::error_code ec;
  if (std::filesystem::exists(p, ec) || argument.find('/') != std::string::npos) return p;
  const std::string stem = p.extension() == ".toml" ? p.stem().string() : argument;
  std::vector<std::string> names;
  for (const auto& file : shipped_scenarios()) {
    if (file.stem() == stem) return file;
    names.push_back(file.stem().string());
  }
  throw common::InputError({"unknown scenario '" + argument +
                            "': no such file and no shipped scenario of that name" +
                            common::did_you_mean(stem, names)});
}

}  // namespace divesim::scenario
