// Input for the GUI's ImGui context through the pre-1.87 IO fields ImGui 1.86 has (io.MousePos,
// io.MouseDown, io.MouseWheel, io.KeysDown, characters), from the GLFW window or injected by a script:
// both go through the same fields, so a scripted click presses the same buttons a person would.
#pragma once

#include <deque>
#include <string>

struct GLFWwindow;
struct ImGuiIO;

namespace divesim::gui {

class WindowInput {
 public:
  // Installs the character and scroll callbacks on the window (its user pointer is set to this).
  explicit WindowInput(GLFWwindow* window);

  // Before ImGui::NewFrame: copies the window's mouse and keys into io, or the next injected event.
  void feed(ImGuiIO& io);
  // A left click at window pixel (x, y): pressed in one frame, released in the next.
  void inject_click(float x, float y);
  bool injecting() const { return !injected_.empty(); }

  // Wheel clicks and drag since the last frame, for the 3D view (when ImGui does not want the mouse).
  double wheel() const { return frame_wheel_; }

 private:
  struct Injected {
    float x, y;
    bool down;
  };
  static void on_char(GLFWwindow* window, unsigned int codepoint);
  static void on_scroll(GLFWwindow* window, double dx, double dy);

  GLFWwindow* window_;
  std::deque<Injected> injected_;
  std::u32string typed_;
  double wheel_ = 0.0, frame_wheel_ = 0.0;
};

}  // namespace divesim::gui
