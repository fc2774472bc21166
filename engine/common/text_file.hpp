// Reading a whole file into memory: scenarios, vehicles, sweeps, telemetry, scripts, rule bases,
// shaders. One place, one message when it fails.
#pragma once

#include <filesystem>
#include <string>

namespace divesim::common {

// The bytes of the file as they are (no newline translation). Throws InputError
// "FILE: cannot open: REASON" when it cannot be opened (a folder included), "FILE: cannot read: REASON" when
// reading fails part way.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace divesim::common
