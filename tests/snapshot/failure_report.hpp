// What a failed snapshot comparison leaves behind: actual, expected and diff files in the build tree
// (snapshot_paths.hpp: artifact_dir) and a message that names them and the one command that updates the
// goldens on purpose.
#pragma once

#include <filesystem>
#include <string>

namespace divesim::snapshot {

// Writes <artifacts>/<stem>.actual<ext> and .diff<ext> and copies the golden to .expected<ext>; returns
// the lines naming them. (Frames: frame_artifacts.hpp.)
std::string keep_text_artifacts(const std::string& scenario, const std::string& stem, const std::string& ext,
                                const std::string& actual, const std::string& diff,
                                const std::filesystem::path& golden);

// "If the change is intended, update the goldens with:\n  <command>\n" (and review the diff before
// committing).
std::string update_hint();

// The message for a scenario without a golden file.
std::string missing_golden(const std::string& scenario, const std::filesystem::path& file);

}  // namespace divesim::snapshot
