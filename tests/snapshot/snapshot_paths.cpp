#include "snapshot_paths.hpp"

#include <algorithm>

#include "common/paths.hpp"

namespace divesim::snapshot {

std::vector<std::filesystem::path> shipped_scenarios() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(common::data_path("assets/scenarios"))) {
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path golden_root() {
  return std::filesystem::path(DIVESIM_SOURCE_DIR) / "tests" / "snapshot" / "golden";
}

std::filesystem::path golden_dir(const std::string& scenario) {
  return golden_root() / scenario;
}

std::vector<std::string> golden_scenarios() {
  std::vector<std::string> names;
  if (!std::filesystem::is_directory(golden_root())) return names;
  for (const auto& entry : std::filesystem::directory_iterator(golden_root())) {
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path artifact_dir(const std::string& scenario) {
  const auto dir = std::filesystem::path(DIVESIM_BINARY_DIR) / "test_artifacts" / "snapshot" / scenario;
  std::filesystem::create_directories(dir);
  return dir;
}

std::string update_command() {
  return "cmake --build " + std::filesystem::path(DIVESIM_BINARY_DIR).string() + " --target update-goldens";
}

}  // namespace divesim::snapshot
