#include "common/paths.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace divesim::common {
namespace {

std::filesystem::path executable_dir() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : exe.parent_path();
}

std::filesystem::path& library_data_root() {
  static std::filesystem::path root;
  return root;
}

}  // namespace

void set_library_data_root(const std::filesystem::path& root) {
  library_data_root() = root;
}

std::filesystem::path data_path(std::string_view relative) {
  std::vector<std::filesystem::path> roots;
  if (const char* env = std::getenv("DIVESIM_DATA_DIR"); env && *env) roots.emplace_back(env);
  if (!library_data_root().empty()) roots.push_back(library_data_root());
  if (auto dir = executable_dir(); !dir.empty()) roots.push_back(dir.parent_path() / "share" / "divesim");
  roots.emplace_back(DIVESIM_SOURCE_DIR);
  std::string tried;
  for (const auto& root : roots) {
    auto candidate = root / relative;
    if (std::filesystem::exists(candidate)) return candidate;
    tried += "\n  " + candidate.string();
  }
  throw std::runtime_error("data file '" + std::string(relative) + "' not found; looked in:" + tried);
}

std::filesystem::path path_relative_to(const std::filesystem::path& dir, const std::string& written) {
  const std::filesystem::path p(written);
  return p.is_absolute() ? p : dir / p;
}

std::optional<std::filesystem::path> find_named_file(const std::string& written,
                                                     const std::filesystem::path& dir, std::string& tried) {
  const std::filesystem::path p(written);
  std::vector<std::filesystem::path> candidates;
  if (p.is_absolute()) {
    candidates.push_back(p);
  } else {
    candidates.push_back(dir / p);
    try {
      candidates.push_back(data_path("assets/" + written));
    } catch (const std::runtime_error&) {
      candidates.push_back(std::filesystem::path("assets") / p);  // not there either: only for the message
    }
  }
  for (const auto& c : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(c, ec)) return std::filesystem::weakly_canonical(c, ec);
    tried += (tried.empty() ? "" : ", ") + c.string();
  }
  return std::nullopt;
}

}  // namespace divesim::common
