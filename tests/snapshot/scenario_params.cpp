#include "scenario_params.hpp"

#include <cctype>
#include <exception>

#include "snapshot_paths.hpp"

namespace divesim::snapshot {

std::vector<std::filesystem::path> scenario_params() {
  try {
    return shipped_scenarios();
  } catch (const std::exception&) {
    return {};
  }
}

std::string ScenarioParamName::operator()(const ::testing::TestParamInfo<std::filesystem::path>& info) const {
  std::string name = info.param.stem().string();
  for (char& c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
  }
  return name;
}

}  // namespace divesim::snapshot
