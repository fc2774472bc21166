// Locates the controllers' data files (the fuzzy rule bases under assets/fuzzy/). Same search order
// as sim::data_path, repeated here because control must not depend on sim (design.md §3):
// $DIVESIM_DATA_DIR, the installed share/divesim beside the executable, the source tree.
#pragma once

#include <filesystem>
#include <string_view>

namespace divesim::control {

// Throws std::runtime_error naming every place it looked when the file is in none of them.
std::filesystem::path find_data_file(std::string_view relative);

}  // namespace divesim::control
