// Where GL calls go: an offscreen OSMesa context or a GLFW window, behind one interface so the scene, HUD
// and figures have a single code path (platform.md §3). This header includes no GL header on purpose:
// GL/osmesa.h pulls in GL/gl.h, which must never meet glad's gl.h in one translation unit.
#pragma once

namespace divesim::render {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  virtual void make_current() = 0;
  // Resolves GL entry points for this context (OSMesaGetProcAddress / glfwGetProcAddress).
  virtual GlProcLoader proc_loader() const = 0;
  // The framebuffer a finished frame is shown in: 0 for a window's back buffer. An offscreen context has
  // no visible framebuffer and returns false from has_window().
  virtual bool has_window() const = 0;
  // Shows the back buffer (window) or does nothing (offscreen).
  virtual void present() = 0;
  // The drawable size in pixels (window) or the buffer size (offscreen).
  virtual int width() const = 0;
  virtual int height() const = 0;
};

}  // namespace divesim::render
