// What the frames show, measured in pixels: deterministic output, the hull in view and tilting with the
// pitch in the side view, fins moving with the applied stern angle, the HUD present, the scene following
// the state.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "gl_test_context.hpp"
#include "image_analysis.hpp"
#include "mesh_checks.hpp"
#include "render/frame_renderer.hpp"
#include "render/framebuffer.hpp"
#include "render/gl.hpp"
#include "render/hull_mesh.hpp"
#include "render/image_file.hpp"
#include "render/scene_renderer.hpp"
#include "render/uncovered_area.hpp"
#include "render_hooks.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::render {
namespace {

using testing::Image;
using testing::RenderHooks;

constexpr double kDeg = std::numbers::pi / 180.0;

FrameSettings settings(int width, int height) {
  FrameSettings s;
  s.width = width;
  s.height = height;
  return s;
}

Image render(FrameRenderer& renderer, const telemetry::Telemetry& telemetry, double t, CameraMode mode,
             const char* artifact = nullptr) {
  const Timeline timeline(telemetry);
  CameraSettings camera;
  camera.mode = mode;
  camera.tripod = tripod_for(timeline.at(0.0));
  renderer.render(timeline, t, camera, t, 1.0F / 30.0F);
  Image image{renderer.settings().width, renderer.settings().height, {}};
  renderer.read_rgb(image.rgb);
  if (artifact != nullptr)
    write_png(testing::artifact_dir() / artifact, image.width, image.height, image.rgb);
  return image;
}

class FrameContent : public ::testing::Test {
 protected:
  void SetUp() override { testing::ensure_gl(); }
};

TEST_F(FrameContent, SameStateRendersIdenticalPixelsTwiceAndInAFreshRenderer) {
  const auto telemetry = testing::synthetic_dive();
  FrameRenderer renderer(settings(480, 270));
  const Image first = render(renderer, telemetry, 42.0, CameraMode::chase);
  const Image second = render(renderer, telemetry, 42.0, CameraMode::chase);
  EXPECT_EQ(first.rgb, second.rgb);
  FrameRenderer fresh(settings(480, 270));
  const Image third = render(fresh, telemetry, 42.0, CameraMode::chase);
  EXPECT_EQ(first.rgb, third.rgb);
}

TEST_F(FrameContent, HullIsVisibleFromEveryCamera) {
  const auto telemetry = testing::synthetic_dive();
  FrameRenderer renderer(settings(640, 360));
  testing::leave_out_hud(renderer);
  for (auto mode : {CameraMode::chase, CameraMode::side, CameraMode::orbit, CameraMode::fixed}) {
    const std::string name = "camera_" + to_string(mode) + ".png";
    // The tripod stays at the start, so it sees the vehicle early, before the fog swallows it.
    const double t = mode == CameraMode::fixed ? 15.0 : 60.0;
    const Image image = render(renderer, telemetry, t, mode, name.c_str());
    const auto shape = testing::hull_shape(image);
    const std::size_t minimum = 1500U;
    EXPECT_GT(shape.pixels, minimum) << to_string(mode);
    EXPECT_LT(shape.pixels, static_cast<std::size_t>(image.width * image.height) / 3U) << to_string(mode);
  }
}

TEST_F(FrameContent, NothingButTheHullHasTheHullColour) {
  // The same views with the vehicle left out: water, seabed, surface, reference plane and trail must not
  // pass for hull, or the hull counts above would prove nothing.
  const auto telemetry = testing::synthetic_dive();
  FrameRenderer renderer(settings(640, 360));
  testing::leave_out_hud(renderer);
  RenderHooks::scene_variant(renderer).vehicle = false;
  for (auto mode : {CameraMode::chase, CameraMode::side, CameraMode::orbit, CameraMode::fixed}) {
    const std::string name = "no_vehicle_" + to_string(mode) + ".png";
    const Image image = render(renderer, telemetry, 60.0, mode, name.c_str());
    EXPECT_LT(testing::hull_shape(image).pixels, 10U) << to_string(mode);
  }
}

TEST_F(FrameContent, SideViewSilhouetteTiltsWithPitch) {
  FrameRenderer renderer(settings(640, 360));
  testing::leave_out_hud(renderer);
  double previous_angle = -90.0;
  for (double pitch_deg : {-20.0, -8.0, 0.0, 8.0, 20.0}) {
    const auto telemetry = testing::still_vehicle(15.0, pitch_deg * kDeg);
    const std::string name = "side_pitch_" + std::to_string(static_cast<int>(pitch_deg)) + ".png";
    const Image image = render(renderer, telemetry, 0.5, CameraMode::side, name.c_str());
    const auto shape = testing::hull_shape(image);
    ASSERT_GT(shape.pixels, 2000U) << pitch_deg;
    // Nose up (theta > 0) turns the silhouette counter-clockwise on screen: x runs to the right.
    EXPECT_NEAR(shape.axis_angle_deg, pitch_deg, 2.5)
        << "pitch " << pitch_deg << " deg, silhouette " << shape.axis_angle_deg;
    EXPECT_GT(shape.axis_angle_deg, previous_angle);
    previous_angle = shape.axis_angle_deg;
    // The side camera keeps the vehicle centred.
    EXPECT_NEAR(shape.centroid_x, 320.0, 40.0);
    EXPECT_NEAR(shape.centroid_y, 180.0, 40.0);
  }
}

TEST_F(FrameContent, SternPlanesMoveWithTheAppliedAngle) {
  FrameRenderer renderer(settings(640, 360));
  testing::leave_out_hud(renderer);
  const Image neutral = render(renderer, testing::still_vehicle(15.0, 0.0, 0.0), 0.5, CameraMode::side);
  const Image deflected = render(renderer, testing::still_vehicle(15.0, 0.0, 25.0 * kDeg), 0.5,
                                 CameraMode::side, "side_stern_25.png");
  const Image same = render(renderer, testing::still_vehicle(15.0, 0.0, 0.0), 0.5, CameraMode::side);
  EXPECT_EQ(testing::differing_pixels(neutral, same, 0, 0, 640, 360), 0U);
  // The planes sit at the stern: the change is there (left of centre in the side view), not at the bow.
  const std::size_t stern_change = testing::differing_pixels(neutral, deflected, 0, 0, 320, 360, 20);
  const std::size_t bow_change = testing::differing_pixels(neutral, deflected, 400, 0, 640, 360, 20);
  EXPECT_GT(stern_change, 40U);
  EXPECT_EQ(bow_change, 0U);
}

TEST_F(FrameContent, HudDrawsItsPanelsAndCharts) {
  const auto telemetry = testing::synthetic_dive();
  FrameRenderer with_hud(settings(1280, 720));
  FrameRenderer without(settings(1280, 720));
  testing::leave_out_hud(without);
  const Image a = render(with_hud, telemetry, 80.0, CameraMode::chase, "hud_chase.png");
  const Image b = render(without, telemetry, 80.0, CameraMode::chase, "no_hud_chase.png");
  // Top-left text panel, top-right controller panel and the strip charts at the bottom all change pixels.
  const auto region = [&](int x0, int y0, int x1, int y1) {
    return static_cast<double>(testing::differing_pixels(a, b, x0, y0, x1, y1)) / ((x1 - x0) * (y1 - y0));
  };
  EXPECT_GT(region(20, 20, 370, 200), 0.3);
  EXPECT_GT(region(950, 20, 1260, 120), 0.3);
  EXPECT_GT(region(20, 560, 620, 700), 0.3);
  // Outside the HUD the two renders are the same scene.
  EXPECT_LT(region(480, 260, 800, 420), 0.01);
}

// The panels are opaque: what the scene would draw behind them never shows (FrameRenderer has the scene
// fill them first and shade nothing there). Checked where the state panel has no text at 720p (right of
// the values of its last two rows, heave and thrust), in two frames whose scenes differ there.
TEST_F(FrameContent, HudPanelsAreOpaque) {
  const auto telemetry = testing::synthetic_dive();
  FrameRenderer renderer(settings(1280, 720));
  const Image early = render(renderer, telemetry, 5.0, CameraMode::chase, "hud_opaque_chase_t5.png");
  const Image late = render(renderer, telemetry, 110.0, CameraMode::side, "hud_opaque_side_t110.png");
  FrameRenderer scene_only(settings(1280, 720));
  testing::leave_out_hud(scene_only);
  const Image early_scene = render(scene_only, telemetry, 5.0, CameraMode::chase);
  const Image late_scene = render(scene_only, telemetry, 110.0, CameraMode::side);
  EXPECT_GT(testing::differing_pixels(early_scene, late_scene, 280, 172, 362, 206), 82U * 34U / 2U);
  std::size_t other = 0;
  for (const Image* image : {&early, &late}) {
    for (int y = 172; y < 206; ++y) {
      for (int x = 280; x < 362; ++x) {
        const std::uint8_t* p =
            &image->rgb[(static_cast<std::size_t>(y) * 1280U + static_cast<std::size_t>(x)) * 3U];
        other += p[0] != 10 || p[1] != 27 || p[2] != 40;  // the panel colour (hud.cpp)
      }
    }
  }
  EXPECT_EQ(other, 0U);
}

// Frames at `times` with the HUD's fixed layer cached are the same bytes as frames with every item drawn
// into them, and the cache rasterised the layer once.
void expect_fixed_layer_drawn_once(const telemetry::Telemetry& telemetry,
                                   std::initializer_list<double> times) {
  FrameRenderer cached(settings(1280, 720));
  FrameRenderer direct(settings(1280, 720));
  RenderHooks::hud_variant(direct).cache_fixed_layer = false;
  for (const double t : times) {
    const Image copied = render(cached, telemetry, t, CameraMode::chase);
    const Image drawn = render(direct, telemetry, t, CameraMode::chase);
    EXPECT_EQ(testing::differing_pixels(copied, drawn, 0, 0, 1280, 720), 0U) << "t = " << t << " s";
  }
  EXPECT_EQ(RenderHooks::fixed_layer_draws(cached), 1U);
  EXPECT_EQ(RenderHooks::fixed_layer_draws(direct), 0U);
}

// The HUD's fixed layer (outlines, titles, labels, gains, the charts' axes) is rasterised once and copied
// into the later frames.
TEST_F(FrameContent, HudFixedLayerIsDrawnOnceAndCopiedIntoTheSamePixels) {
  expect_fixed_layer_drawn_once(testing::synthetic_dive(), {20.0, 45.0, 70.0});  // 120 s: the axes stay put
}

// Past the charts' 120 s window their time axis scrolls with every frame: it moves to the changing layer,
// and the fixed one is still drawn once (it was drawn again for every frame of a long run).
TEST_F(FrameContent, ScrollingChartAxesLeaveTheHudFixedLayerDrawnOnce) {
  expect_fixed_layer_drawn_once(testing::synthetic_dive(300.0, 10.0), {150.0, 175.0, 200.0});
}

// Scissoring the scene to the open areas between the panels (and drawing open water and the surface once
// per area) leaves out only what the panels hide: the same bytes as the scene drawn over the whole frame.
TEST_F(FrameContent, SceneScissoredToTheOpenAreasDrawsTheSamePixels) {
  const auto telemetry = testing::synthetic_dive();
  const Timeline timeline(telemetry);
  const int w = 640, h = 360;
  SceneInput in;
  in.timeline = &timeline;
  in.now = timeline.at(30.0);
  in.camera = camera_pose(CameraSettings{}, in.now);
  in.width = w;
  in.height = h;
  const Eigen::Vector3f colour(0.04F, 0.1F, 0.16F);
  in.panels = {{{7, 7, 180, 100}, colour}, {{473, 7, 160, 190}, colour}, {{0, 256, 640, 104}, colour}};
  SceneRenderer scene(SceneOptions{});
  Framebuffer target(w, h, 0);
  std::array<Image, 2> images;
  std::vector<PixelRect> covered;
  for (const auto& panel : in.panels) covered.push_back(panel.rect);
  for (std::size_t k = 0; k < images.size(); ++k) {
    in.open_areas = k == 0 ? std::vector<PixelRect>{} : uncovered_area(w, h, covered);
    if (k == 1) {
      ASSERT_GT(in.open_areas.size(), 3U);
    }
    target.bind_for_drawing();
    scene.draw(in);
    images[k] = Image{w, h, {}};
    target.read_rgb(images[k].rgb);
  }
  EXPECT_EQ(testing::differing_pixels(images[0], images[1], 0, 0, w, h), 0U);
}

// The seabed beyond SeabedDetail's fade is drawn flat with the texture's and caustics' means, which the
// textured part has faded to there: the same pixels as the textured shader all the way (no seam), and
// different ones only from a seabed textured everywhere, by what the fog leaves of the sand's detail.
TEST_F(FrameContent, FarSeabedContinuesTheTexturedOneWithoutASeam) {
  const auto telemetry = testing::synthetic_dive();
  const Timeline timeline(telemetry);
  const int w = 640, h = 360;
  for (const CameraMode mode : {CameraMode::chase, CameraMode::side}) {
    SceneInput in;
    in.timeline = &timeline;
    in.now = timeline.at(30.0);
    CameraSettings camera;
    camera.mode = mode;
    in.camera = camera_pose(camera, in.now);
    in.width = w;
    in.height = h;
    const auto draw = [&](const SeabedDetail& detail, bool flat_far_part = true) {
      SceneOptions options;
      options.seabed_detail = detail;
      SceneRenderer scene(options);
      testing::leave_out_marks_and_vehicle(scene);  // the floor alone
      RenderHooks::variant(scene).flat_far_part = flat_far_part;
      Framebuffer target(w, h, 0);
      target.bind_for_drawing();
      scene.draw(in);
      Image image{w, h, {}};
      target.read_rgb(image.rgb);
      return image;
    };
    const Image split = draw(SeabedDetail{});
    SeabedDetail no_fade;
    no_fade.fade_start_m = 1.0e4;
    no_fade.fade_end_m = 2.0e4;
    write_png(testing::artifact_dir() / (mode == CameraMode::chase ? "seabed_chase.png" : "seabed_side.png"),
              w, h, split.rgb);
    EXPECT_EQ(testing::differing_pixels(split, draw(SeabedDetail{}, false), 0, 0, w, h, 1), 0U);
    const Image full = draw(no_fade);
    EXPECT_GT(testing::differing_pixels(split, full, 0, 0, w, h, 0), static_cast<std::size_t>(w * h / 50));
    EXPECT_LT(testing::differing_pixels(split, full, 0, 0, w, h, 12), static_cast<std::size_t>(w * h / 1000));
  }
}

// Open water drawn only on the band around the horizon where it can show gives the same pixels as open
// water over the whole screen, from every camera, over a calm and a wavy sea, with the seabed near and
// far; a camera among the waves gets the whole screen.
TEST_F(FrameContent, OpenWaterBandDrawsTheSamePixelsAsTheWholeScreen) {
  const auto telemetry = testing::synthetic_dive();
  const Timeline timeline(telemetry);
  const int w = 480, h = 270;
  struct Case {
    CameraMode mode;
    double t;
    double seabed_depth_m;
    bool waves;
    bool band;  // false: the camera is among the waves, open water is drawn over the whole screen
  };
  const Case cases[] = {{CameraMode::chase, 30.0, 0.0, false, true},
                        {CameraMode::side, 5.0, 0.0, false, true},
                        {CameraMode::orbit, 60.0, 30.0, true, true},
                        {CameraMode::fixed, 110.0, 0.0, false, true},
                        {CameraMode::chase, 1.0, 60.0, true, false}};
  for (const Case& c : cases) {
    SceneInput in;
    in.timeline = &timeline;
    in.now = timeline.at(c.t);
    CameraSettings camera;
    camera.mode = c.mode;
    camera.tripod = tripod_for(timeline.at(0.0));
    in.camera = camera_pose(camera, in.now);
    in.width = w;
    in.height = h;
    std::array<Image, 2> images;
    for (std::size_t k = 0; k < images.size(); ++k) {
      SceneOptions options;
      options.seabed_depth_m = c.seabed_depth_m;
      if (c.waves) options.waves = {{0.6, 0.9, 0.083, 0.4, 0.0}, {0.3, 1.4, 0.2, -1.0, 1.0}};
      SceneRenderer scene(options);
      RenderHooks::variant(scene).open_water_band = k == 0;  // else the whole screen, the reference
      Framebuffer target(w, h, 0);
      target.bind_for_drawing();
      glClearColor(1.0F, 0.0F, 1.0F, 1.0F);  // what a pixel left out would show
      glClear(GL_COLOR_BUFFER_BIT);
      scene.draw(in);
      EXPECT_EQ(RenderHooks::drew_open_water_band(scene), k == 0 && c.band)
          << to_string(c.mode) << " at t = " << c.t;
      images[k] = Image{w, h, {}};
      target.read_rgb(images[k].rgb);
    }
    EXPECT_EQ(testing::differing_pixels(images[0], images[1], 0, 0, w, h, 1), 0U)
        << to_string(c.mode) << " at t = " << c.t;
  }
}

TEST_F(FrameContent, SceneFollowsTheState) {
  const auto telemetry = testing::synthetic_dive();
  FrameRenderer renderer(settings(640, 360));
  testing::leave_out_hud(renderer);
  const Image early = render(renderer, telemetry, 5.0, CameraMode::side, "side_t5.png");
  const Image late = render(renderer, telemetry, 110.0, CameraMode::side, "side_t110.png");
  EXPECT_GT(testing::differing_pixels(early, late, 0, 0, 640, 360), 640U * 360U / 20U);
  // Early in the dive the vehicle descends steeply (nose down); at the end it is nearly level.
  EXPECT_LT(testing::hull_shape(early).axis_angle_deg, -5.0);
  EXPECT_NEAR(testing::hull_shape(late).axis_angle_deg, 0.0, 2.0);
}

TEST(HullModel, StaysWithinTheTriangleBudgetAndHasEveryMovingPart) {
  const auto parts = make_infante_model();
  std::size_t triangles = 0;
  int planes = 0, rudders = 0, propellers = 0;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9F), hi = -lo;
  for (const auto& part : parts) {
    triangles += part.mesh.triangle_count();
    planes += part.motion == PartMotion::stern_plane;
    rudders += part.motion == PartMotion::rudder;
    propellers += part.motion == PartMotion::propeller;
    if (part.motion == PartMotion::fixed) {
      for (const auto& v : part.mesh.vertices) {
        lo = lo.cwiseMin(v.position);
        hi = hi.cwiseMax(v.position);
      }
    }
  }
  EXPECT_LE(triangles, 5000U);
  EXPECT_EQ(planes, 2);
  EXPECT_EQ(rudders, 2);
  EXPECT_EQ(propellers, 2);
  const Eigen::Vector3f size = hi - lo;  // body (without the mast) about 4.5 x 1.1 x 0.6 m
  EXPECT_NEAR(size.x(), 4.5F, 0.05F);
  EXPECT_NEAR(size.y(), 1.1F, 0.05F);
  EXPECT_NEAR(size.z(), 0.6F + 0.28F, 0.05F);
}

// What culling back faces relies on (mesh_checks.hpp).
TEST(HullModel, EveryPartIsClosedAndWoundCounterClockwiseFromOutside) {
  for (const auto& part : make_infante_model()) {
    const testing::MeshCheck check = testing::check_mesh(part.mesh);
    EXPECT_EQ(check.wound_outward, check.proper_triangles)
        << "part with motion " << static_cast<int>(part.motion);
    EXPECT_EQ(check.open_edges, 0U) << "part with motion " << static_cast<int>(part.motion);
  }
}

}  // namespace
}  // namespace divesim::render
