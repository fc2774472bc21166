#include "gui/window_input.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cfloat>

namespace divesim::gui {
namespace {

// ImGui 1.86 keeps a user key map: ImGuiKey_* -> the platform's key codes in io.KeysDown.
void map_keys(ImGuiIO& io) {
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
  io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
  io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
  io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
  io.KeyMap[ImGuiKey_Home] = GLFW_KEY_HOME;
  io.KeyMap[ImGuiKey_End] = GLFW_KEY_END;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_KeyPadEnter] = GLFW_KEY_KP_ENTER;
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
  io.KeyMap[ImGuiKey_C] = GLFW_KEY_C;
  io.KeyMap[ImGuiKey_V] = GLFW_KEY_V;
  io.KeyMap[ImGuiKey_X] = GLFW_KEY_X;
}

constexpr int kTrackedKeys[] = {GLFW_KEY_TAB,       GLFW_KEY_LEFT,  GLFW_KEY_RIGHT,    GLFW_KEY_UP,
                                GLFW_KEY_DOWN,      GLFW_KEY_HOME,  GLFW_KEY_END,      GLFW_KEY_DELETE,
                                GLFW_KEY_BACKSPACE, GLFW_KEY_ENTER, GLFW_KEY_KP_ENTER, GLFW_KEY_ESCAPE,
                                GLFW_KEY_A,         GLFW_KEY_C,     GLFW_KEY_V,        GLFW_KEY_X};

}  // namespace

WindowInput::WindowInput(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window_, this);
  glfwSetCharCallback(window_, &WindowInput::on_char);
  glfwSetScrollCallback(window_, &WindowInput::on_scroll);
}

void WindowInput::on_char(GLFWwindow* window, unsigned int codepoint) {
  static_cast<WindowInput*>(glfwGetWindowUserPointer(window))
      ->typed_.push_back(static_cast<char32_t>(codepoint));
}

void WindowInput::on_scroll(GLFWwindow* window, double, double dy) {
  static_cast<WindowInput*>(glfwGetWindowUserPointer(window))->wheel_ += dy;
}

void WindowInput::inject_click(float x, float y) {
  injected_.push_back({x, y, true});
  injected_.push_back({x, y, false});
}

void WindowInput::feed(ImGuiIO& io) {
  map_keys(io);
  frame_wheel_ = wheel_;
  wheel_ = 0.0;
  if (!injected_.empty()) {
    const Injected e = injected_.front();
    injected_.pop_front();
    io.MousePos = ImVec2(e.x, e.y);
    io.MouseDown[0] = e.down;
    io.MouseDown[1] = io.MouseDown[2] = false;
    io.MouseWheel = 0.0F;
    return;
  }
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_, &x, &y);
  // Window coordinates to framebuffer pixels (equal except on scaled displays).
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  io.MousePos = ImVec2(static_cast<float>(x * fw / ww), static_cast<float>(y * fh / wh));
  if (glfwGetWindowAttrib(window_, GLFW_FOCUSED) == 0) io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = glfwGetMouseButton(window_, b) == GLFW_PRESS;
  io.MouseWheel = static_cast<float>(frame_wheel_);
  for (int key : kTrackedKeys) io.KeysDown[key] = glfwGetKey(window_, key) == GLFW_PRESS;
  io.KeyCtrl = glfwGetKey(window_, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
               glfwGetKey(window_, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
  io.KeyShift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  for (char32_t c : typed_) io.AddInputCharacter(static_cast<unsigned int>(c));
  typed_.clear();
}

}  // namespace divesim::gui
