// The scenarios that ship in assets/scenarios, and scenario arguments given by name instead of path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace divesim::scenario {

// assets/scenarios/*.toml under the data root (common::data_path), sorted; empty when the data root
// has no such folder.
std::vector<std::filesystem::path> shipped_scenarios();

// A scenario argument from the command line as a file to load: the argument itself when such a file
// exists or it contains a '/'; else the shipped scenario of that name ("default" or "default.toml").
// Throws InputError "unknown scenario 'NAME': no such file and no shipped scenario of that name"
// (with "; did you mean 'X'?" when a shipped name is close) when it is neither.
std::filesystem::path resolve_scenario_argument(const std::string& argument);

}  // namespace divesim::scenario
