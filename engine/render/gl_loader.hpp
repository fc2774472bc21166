// Fills glad's function pointers from a context. Call once after the context is current; the pointers are
// process-wide, which is fine because a process drives one kind of context at a time.
#pragma once

#include <string>

#include "render/gl_context.hpp"

namespace divesim::render {

struct GlInfo {
  std::string version;   // GL_VERSION
  std::string renderer;  // GL_RENDERER
  int max_samples = 0;   // GL_MAX_SAMPLES (0 or 1: no MSAA)
};

// Throws std::runtime_error when the loader finds no GL 3.3 core entry points.
GlInfo load_gl(GlContext& context);

}  // namespace divesim::render
