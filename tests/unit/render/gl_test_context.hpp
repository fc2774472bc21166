// One OSMesa context per test program (no X server needed), created on first use and kept current.
#pragma once

#include <filesystem>

#include "render/osmesa_context.hpp"

namespace divesim::render::testing {

void ensure_gl();
// Where tests leave the pictures they made, for a person to look at (and for failures).
std::filesystem::path artifact_dir();

}  // namespace divesim::render::testing
