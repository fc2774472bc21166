// The side panel's cached picture (gui/panel_picture): what reaches the window is exactly what ImGui's
// backend draws directly, and the picture is rasterised again only when the panel's draw lists change.
// OSMesa, no display needed.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "gui/panel_picture.hpp"
#include "render/framebuffer.hpp"
#include "render/gl.hpp"
#include "render/imgui_layer.hpp"
#include "suite_gl_test.hpp"

namespace divesim::gui {
namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr PixelRect kPanel{900, 0, 380, 720};

// "" when two RGB frames are equal; else how many pixels differ, and where (top-down rows).
std::string difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) return "sizes differ";
  std::size_t n = 0;
  int x0 = kWidth, x1 = -1, y0 = kHeight, y1 = -1;
  for (std::size_t i = 0; i < a.size(); i += 3) {
    if (a[i] == b[i] && a[i + 1] == b[i + 1] && a[i + 2] == b[i + 2]) continue;
    ++n;
    const int x = static_cast<int>((i / 3) % kWidth), y = static_cast<int>((i / 3) / kWidth);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (n == 0) return "";
  return std::to_string(n) + " pixels differ in x " + std::to_string(x0) + ".." + std::to_string(x1) +
         ", y " + std::to_string(y0) + ".." + std::to_string(y1);
}

class PanelPictureTest : public SuiteGlTest {
 protected:
  // One ImGui frame: a label over the 3D view, the docked panel, and optionally a window that
  // reaches out of the panel (as a tooltip can).
  void lay_out(const std::string& time_text, bool with_tooltip) {
    layer_.begin_frame(kWidth, kHeight, 1.0F / 30.0F);
    layer_.background()->AddText(ImVec2(140.0F, 220.0F), IM_COL32(230, 230, 230, 255), "5 m");
    ImGui::SetNextWindowPos(ImVec2(900.0F, 0.0F));
    ImGui::SetNextWindowSize(ImVec2(380.0F, 720.0F));
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize);
    ImGui::TextUnformatted(time_text.c_str());
    ImGui::Button("Pause", ImVec2(80, 0));
    static double value = 0.5;
    ImGui::SliderScalar("gain", ImGuiDataType_Double, &value, &kLo, &kHi);
    ImGui::End();
    if (with_tooltip) {
      ImGui::SetNextWindowPos(ImVec2(820.0F, 300.0F));
      ImGui::Begin("tip", nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_AlwaysAutoResize);
      ImGui::TextUnformatted("reaches over the 3D view");
      ImGui::End();
    }
    ImGui::Render();
  }

  static std::vector<std::uint8_t> pixels(const render::Framebuffer& fb) {
    std::vector<std::uint8_t> rgb;
    fb.read_rgb(rgb);
    return rgb;
  }

  // The same frame drawn directly, as ImGuiLayer::render does, over the window's clear colour.
  std::vector<std::uint8_t> drawn_directly() {
    direct_.bind_for_drawing();
    glClearColor(0.09F, 0.10F, 0.13F, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return pixels(direct_);
  }

  bool drawn_through(PanelPicture& picture) {
    window_.bind_for_drawing();
    glClearColor(0.09F, 0.10F, 0.13F, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    return picture.render(*ImGui::GetDrawData(), kPanel, kHeight);
  }

  static constexpr double kLo = 0.0, kHi = 1.0;
  render::ImGuiLayer layer_{15.0F};
  render::Framebuffer direct_{kWidth, kHeight, 0}, window_{kWidth, kHeight, 0};
};

TEST_F(PanelPictureTest, TheWindowShowsWhatImGuiDrawsDirectly) {
  PanelPicture picture;
  for (const bool tooltip : {false, true}) {
    SCOPED_TRACE(tooltip ? "with a window reaching out of the panel" : "panel and a label over the view");
    lay_out("t = 12.3 s", tooltip);
    drawn_through(picture);
    EXPECT_EQ(difference(pixels(window_), drawn_directly()), "");
    lay_out("t = 12.3 s", tooltip);
    EXPECT_FALSE(drawn_through(picture)) << "the same panel again";
    EXPECT_EQ(difference(pixels(window_), drawn_directly()), "") << "the reused picture";
  }
}

TEST_F(PanelPictureTest, RasterisedAgainOnlyWhenThePanelChanges) {
  PanelPicture picture;
  lay_out("t = 12.3 s", false);
  EXPECT_TRUE(drawn_through(picture)) << "the first frame";
  lay_out("t = 12.3 s", false);
  EXPECT_FALSE(drawn_through(picture));
  lay_out("t = 12.4 s", false);
  EXPECT_TRUE(drawn_through(picture)) << "the time shown changed";
  EXPECT_EQ(difference(pixels(window_), drawn_directly()), "");
  lay_out("t = 12.4 s", true);
  EXPECT_FALSE(drawn_through(picture)) << "a window outside the panel is drawn over the picture, not into it";
}

}  // namespace
}  // namespace divesim::gui
