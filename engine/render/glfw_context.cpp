#include "render/glfw_context.hpp"

#include <GLFW/glfw3.h>  // GLFW_INCLUDE_NONE is defined by the build: no GL header comes with it

#include <stdexcept>
#include <string>

namespace divesim::render {
namespace {

GlProc glfw_proc(const char* name) { return glfwGetProcAddress(name); }

std::string glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description != nullptr ? description : "unknown GLFW error";
}

}  // namespace

GlfwContext::GlfwContext(int width, int height, const std::string& title, bool visible) {
  if (glfwInit() == GLFW_FALSE) throw std::runtime_error("GLFW could not initialise: " + glfw_error());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string why = glfw_error();
    glfwTerminate();
    throw std::runtime_error("GLFW could not open a GL 3.3 core window: " + why);
  }
  make_current();
  glfwSwapInterval(1);
}

GlfwContext::~GlfwContext() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::make_current() { glfwMakeContextCurrent(window_); }

GlProcLoader GlfwContext::proc_loader() const { return &glfw_proc; }

void GlfwContext::present() { glfwSwapBuffers(window_); }

int GlfwContext::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GlfwContext::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

bool GlfwContext::should_close() const { return glfwWindowShouldClose(window_) != 0; }

}  // namespace divesim::render
