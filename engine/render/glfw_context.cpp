#include "render/glfw_context.hpp"

#include <GLFW/glfw3.h>  // GLFW_INCLUDE_NONE is defined by the build: no GL header comes with it
#include <dlfcn.h>
#include <link.h>

#include <stdexcept>
#include <string>

// Whether AddressSanitizer (and with it LeakSanitizer) is compiled in: GCC's macro or clang's feature.
#if defined(__SANITIZE_ADDRESS__)
#define DIVESIM_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DIVESIM_ADDRESS_SANITIZER 1
#endif
#endif

namespace divesim::render {
namespace {

GlProc glfw_proc(const char* name) {
  return glfwGetProcAddress(name);
}

std::string glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description != nullptr ? description : "unknown GLFW error";
}

// glfwTerminate() unloads the X and GL libraries GLFW opened (libGL, libGLX_mesa, the DRI driver), and
// some keep small allocations until exit. LeakSanitizer reports them at exit, when their code is gone:
// "(<unknown module>)", which no suppression can match (tests/sanitizers/lsan.supp lists them by
// library). In sanitizer builds every library loaded once the window is open is therefore marked
// RTLD_NODELETE, so it stays mapped and its leaks carry its name. Release builds unload as usual.
void keep_loaded_libraries_mapped() {
#ifdef DIVESIM_ADDRESS_SANITIZER
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        if (info->dlpi_name != nullptr && info->dlpi_name[0] == '/') {
          // RTLD_NOLOAD: only flags a library already there; the handle's reference is never dropped.
          static_cast<void>(dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE));
        }
        return 0;
      },
      nullptr);
#endif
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
  keep_loaded_libraries_mapped();
}

GlfwContext::~GlfwContext() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::make_current() {
  glfwMakeContextCurrent(window_);
}

GlProcLoader GlfwContext::proc_loader() const {
  return &glfw_proc;
}

void GlfwContext::present() {
  glfwSwapBuffers(window_);
}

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

bool GlfwContext::should_close() const {
  return glfwWindowShouldClose(window_) != 0;
}

}  // namespace divesim::render
