#include "render/gl_loader.hpp"

#include <stdexcept>

#include "render/gl.hpp"

namespace divesim::render {
namespace {

std::string gl_string(GLenum name) {
  const auto* text = glGetString(name);
  return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

GlInfo load_gl(GlContext& context) {
  context.make_current();
  const GLADloadfunc loader = context.proc_loader();
  const int version = gladLoadGL(loader);
  if (version == 0 || GLAD_VERSION_MAJOR(version) < 3 ||
      (GLAD_VERSION_MAJOR(version) == 3 && GLAD_VERSION_MINOR(version) < 3)) {
    throw std::runtime_error("GL 3.3 core entry points could not be loaded from the current context");
  }
  GlInfo info;
  info.version = gl_string(GL_VERSION);
  info.renderer = gl_string(GL_RENDERER);
  glGetIntegerv(GL_MAX_SAMPLES, &info.max_samples);
  return info;
}

}  // namespace divesim::render
