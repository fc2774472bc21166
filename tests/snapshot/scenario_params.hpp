// Parameters of the per-scenario snapshot tests: the shipped scenarios globbed when the test program
// starts, and gtest-safe names for them.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace divesim::snapshot {

// shipped_scenarios(), or none when the data root cannot be found (the inventory test then fails and says
// why).
std::vector<std::filesystem::path> scenario_params();

struct ScenarioParamName {
  std::string operator()(const ::testing::TestParamInfo<std::filesystem::path>& info) const;
};

}  // namespace divesim::snapshot
