// Finds the project's data files (assets/, shaders/) for the executable and the tests, and the files
// that input files name relative to themselves.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace divesim::common {

// Resolves a path relative to the data root, searched in this order: $DIVESIM_DATA_DIR, the root
// given to set_library_data_root, the installed share/divesim beside the executable, the source tree
// the binary was built from. Throws std::runtime_error naming every place it looked when the file is
// in none of them.
std::filesystem::path data_path(std::string_view relative);

// For a library loaded into another program (the Python module, whose executable is python3): the
// share/divesim of the prefix the library was installed into. Call before the first data_path.
void set_library_data_root(const std::filesystem::path& root);

// written as a path: as it is when absolute, else relative to dir (the folder of the file that names
// it: a sweep's base scenario, a GUI script's files).
std::filesystem::path path_relative_to(const std::filesystem::path& dir, const std::string& written);

// A file that a scenario names (its vehicle file, a fuzzy rule base): as written when absolute, else
// beside the scenario (dir), else under the data root's assets/. The first candidate that is a regular
// file, made canonical; nullopt when none is, and then tried lists every candidate, ", " between.
std::optional<std::filesystem::path> find_named_file(const std::string& written,
                                                     const std::filesystem::path& dir, std::string& tried);

}  // namespace divesim::common
