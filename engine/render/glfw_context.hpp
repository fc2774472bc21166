// A GL 3.3 core window through GLFW (built only with DIVESIM_GUI=ON). The same renderer draws into it:
// frames are rendered into the renderer's framebuffer object and blitted to the window's back buffer.
#pragma once

#include <string>

#include "render/gl_context.hpp"

struct GLFWwindow;

namespace divesim::render {

class GlfwContext final : public GlContext {
 public:
  // Opens a window; throws std::runtime_error when there is no display or GLFW cannot create the context.
  GlfwContext(int width, int height, const std::string& title, bool visible = true);
  ~GlfwContext() override;

  void make_current() override;
  GlProcLoader proc_loader() const override;
  bool has_window() const override { return true; }
  void present() override;
  int width() const override;
  int height() const override;

  GLFWwindow* window() const { return window_; }
  bool should_close() const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace divesim::render
