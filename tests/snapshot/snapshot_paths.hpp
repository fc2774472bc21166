// Where the snapshot suite finds its inputs and puts its outputs: the shipped scenarios (through the data
// root, so a scratch copy of assets/ can be tested against the committed goldens), the goldens in the source
// tree, the failure artifacts in the build tree, and the one command that regenerates goldens on purpose.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace divesim::snapshot {

// Every assets/scenarios/*.toml, sorted by file name. Globbed when called, so a scenario added after the
// build is still seen (and, without a golden, fails).
std::vector<std::filesystem::path> shipped_scenarios();

// tests/snapshot/golden in the source tree the binary was built from.
std::filesystem::path golden_root();
// golden_root() / scenario name.
std::filesystem::path golden_dir(const std::string& scenario);
// Scenario names that have a golden directory (sorted).
std::vector<std::string> golden_scenarios();

// <build>/test_artifacts/snapshot/<scenario>/, created on first use: actual, expected and diff files of
// a failed comparison.
std::filesystem::path artifact_dir(const std::string& scenario);

// The single command that regenerates every golden deliberately (the CMake target update-goldens).
std::string update_command();

}  // namespace divesim::snapshot
