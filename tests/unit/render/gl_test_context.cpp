#include "gl_test_context.hpp"

#include <memory>

#include "render/gl_loader.hpp"

namespace divesim::render::testing {

void ensure_gl() {
  static std::unique_ptr<OsmesaContext> context;
  if (context) return;
  context = std::make_unique<OsmesaContext>(64, 64);
  load_gl(*context);
}

std::filesystem::path artifact_dir() {
  const auto dir = std::filesystem::path(DIVESIM_BINARY_DIR) / "test_artifacts" / "render";
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace divesim::render::testing
