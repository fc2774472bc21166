// Finds the project's data files (assets/, shaders/) for the executable and the tests.
#pragma once

#include <filesystem>
#include <string_view>

namespace divesim::common {

// Resolves a path relative to the data root, searched in this order: $DIVESIM_DATA_DIR, the
// installed share/divesim beside the executable, the source tree the binary was built from.
// Throws std::runtime_error naming every place it looked when the file is in none of them.
std::filesystem::path data_path(std::string_view relative);

}  // namespace divesim::common
