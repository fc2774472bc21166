#include "control/data_files.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace divesim::control {

std::filesystem::path find_data_file(std::string_view relative) {
  std::vector<std::filesystem::path> roots;
  if (const char* env = std::getenv("DIVESIM_DATA_DIR"); env && *env) roots.emplace_back(env);
  std::error_code ec;
  if (auto exe = std::filesystem::read_symlink("/proc/self/exe", ec); !ec)
    roots.push_back(exe.parent_path().parent_path() / "share" / "divesim");
  roots.emplace_back(DIVESIM_SOURCE_DIR);
  std::string tried;
  for (const auto& root : roots) {
    auto candidate = root / relative;
    if (std::filesystem::exists(candidate)) return candidate;
    tried += "\n  " + candidate.string();
  }
  throw std::runtime_error("data file '" + std::string(relative) + "' not found; looked in:" + tried);
}

}  // namespace divesim::control
