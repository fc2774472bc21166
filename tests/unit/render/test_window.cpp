// The window path (GLFW + GLX, DIVESIM_GUI builds): the same renderer draws into a window and gives the
// same scene pixels as the offscreen OSMesa context. Run under Xvfb by ctest (see CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "gl_test_context.hpp"
#include "image_analysis.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl.hpp"
#include "render/gl_loader.hpp"
#include "render/glfw_context.hpp"
#include "render/osmesa_context.hpp"
#include "render_hooks.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::render {
namespace {

testing::Image draw(const telemetry::Telemetry& telemetry, int width, int height) {
  FrameSettings settings;
  settings.width = width;
  settings.height = height;
  FrameRenderer renderer(settings);
  testing::leave_out_hud(renderer);
  const Timeline timeline(telemetry);
  CameraSettings camera;
  camera.mode = CameraMode::side;
  renderer.render(timeline, 30.0, camera, 30.0, 1.0F / 30.0F);
  testing::Image image{width, height, {}};
  renderer.read_rgb(image.rgb);
  return image;
}

TEST(Window, SameRendererInAGlfwWindowMatchesOffscreen) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run)";
  const auto telemetry = testing::synthetic_dive();
  testing::Image windowed;
  {
    GlfwContext window(320, 180, "divesim test", false);
    const GlInfo info = load_gl(window);
    EXPECT_NE(info.version.find("Core Profile"), std::string::npos) << info.version;
    windowed = draw(telemetry, 320, 180);
    // Show it: blit to the back buffer and swap, as the GUI does.
    FrameSettings settings;
    settings.width = 320;
    settings.height = 180;
    FrameRenderer renderer(settings);
    renderer.framebuffer().blit_to(0, window.width(), window.height());
    window.present();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
  OsmesaContext offscreen(16, 16);
  load_gl(offscreen);
  const testing::Image reference = draw(telemetry, 320, 180);
  EXPECT_GT(testing::hull_shape(windowed).pixels, 500U);
  EXPECT_EQ(testing::differing_pixels(windowed, reference, 0, 0, 320, 180, 0), 0U);
}

}  // namespace
}  // namespace divesim::render
