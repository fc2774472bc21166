// A comparison's pictures (render/fleet.hpp, render/comparison_figures.hpp), measured in pixels: every
// vehicle of the fleet in the frame in its own paint, apart from the others, and no more vehicles than
// runs; the overlaid figures with one curve per controller in its colour.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gl_test_context.hpp"
#include "image_analysis.hpp"
#include "render/comparison_figures.hpp"
#include "render/fleet.hpp"
#include "render/frame_renderer.hpp"
#include "render/image_file.hpp"
#include "render_hooks.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::render {
namespace {

using testing::Image;

class Fleets : public ::testing::Test {
 protected:
  void SetUp() override { testing::ensure_gl(); }
};

// The fleet's frame at time t from the chase camera, without the HUD.
Image fleet_frame(const Fleet& fleet, double t, int width, int height, const char* artifact) {
  FrameSettings settings;
  settings.width = width;
  settings.height = height;
  FrameRenderer renderer(settings);
  testing::leave_out_hud(renderer);
  CameraSettings camera;
  renderer.render(fleet, t, camera, t, 1.0F / 30.0F);
  Image image{width, height, {}};
  renderer.read_rgb(image.rgb);
  write_png(testing::artifact_dir() / artifact, width, height, image.rgb);
  return image;
}

// Pixels of the k-th paint right of the depth ruler (which marks every vehicle's depth in its paint).
testing::PaintPixels paint_in(const Image& image, std::size_t k) {
  const Eigen::Vector3f c = fleet_colour(k);
  const float paint[3] = {c.x(), c.y(), c.z()};
  return testing::paint_pixels(image, paint, image.width / 4, 0, image.width, image.height);
}

std::vector<FleetMember> members(const std::vector<telemetry::Telemetry>& runs) {
  std::vector<FleetMember> out;
  for (std::size_t k = 0; k < runs.size(); ++k)
    out.push_back({&runs[k], "run" + std::to_string(k), fleet_colour(k), "1.0 s", "0.0 %"});
  return out;
}

TEST_F(Fleets, EveryVehicleShowsInItsPaintApartFromTheOthers) {
  // Three runs held at the same depth and attitude: in the water they would be one on top of another.
  const std::vector<telemetry::Telemetry> runs{
      testing::still_vehicle(8.0, 0.0), testing::still_vehicle(8.0, 0.0), testing::still_vehicle(8.0, 0.0)};
  const Fleet fleet(members(runs));
  const Image image = fleet_frame(fleet, 0.5, 480, 270, "fleet_three.png");
  std::vector<testing::PaintPixels> found;
  for (std::size_t k = 0; k < 3; ++k) {
    found.push_back(paint_in(image, k));
    EXPECT_GT(found[k].pixels, 250U) << "vehicle " << k << " in its paint";
  }
  // Drawn side by side: each vehicle's pixels centre well away from the others' (a hull is ~70 px long).
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t b = a + 1; b < 3; ++b) {
      const double apart =
          std::hypot(found[a].centroid_x - found[b].centroid_x, found[a].centroid_y - found[b].centroid_y);
      EXPECT_GT(apart, 40.0) << "vehicles " << a << " and " << b;
    }
  }
  // No paint of a fourth run: as many vehicles as runs.
  EXPECT_LT(paint_in(image, 3).pixels, 5U);
}

TEST_F(Fleets, TwoRunsShowTwoVehicles) {
  const std::vector<telemetry::Telemetry> runs{testing::still_vehicle(8.0, 0.0),
                                               testing::still_vehicle(9.0, 0.1)};
  const Image image = fleet_frame(Fleet(members(runs)), 0.5, 480, 270, "fleet_two.png");
  EXPECT_GT(paint_in(image, 0).pixels, 250U);
  EXPECT_GT(paint_in(image, 1).pixels, 250U);
  EXPECT_LT(paint_in(image, 2).pixels, 5U);
}

TEST_F(Fleets, OffsetsAreAcrossTheStartHeadingOrAlongItAndCentred) {
  const std::vector<telemetry::Telemetry> runs{testing::still_vehicle(8.0, 0.0, 0.0, 0.5),
                                               testing::still_vehicle(8.0, 0.0, 0.0, 0.5),
                                               testing::still_vehicle(8.0, 0.0, 0.0, 0.5)};
  const Fleet fleet(members(runs), 1.0, 4.0);
  const Eigen::Vector3d heading(std::cos(0.5), std::sin(0.5), 0.0);
  EXPECT_NEAR((fleet.offset(0) + fleet.offset(1) + fleet.offset(2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((fleet.offset(2) - fleet.offset(0)).norm(), 8.0, 1e-12);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(fleet.offset(k).dot(heading), 0.0, 1e-12);
    EXPECT_EQ(fleet.offset(k).z(), 0.0);
  }
  // For the side camera, which looks across the heading: along it, the first run ahead.
  const Fleet along(members(runs), 1.0, 4.0, true);
  EXPECT_NEAR((along.offset(0) - along.offset(2)).dot(heading), 8.0, 1e-12);
  EXPECT_NEAR((along.offset(0) + along.offset(1) + along.offset(2)).norm(), 0.0, 1e-12);
}

// The run's depth as drawn in a figure: the pixel of (t, z) on the panel, and whether a pixel within 3 px
// has the colour.
bool curve_near(const Image& image, const ChartFrame& panel, double t, double z, ImU32 colour) {
  const ImVec2 at = panel.to_screen(t, z);
  const int r = static_cast<int>(colour & 0xFFU), g = static_cast<int>((colour >> 8U) & 0xFFU),
            b = static_cast<int>((colour >> 16U) & 0xFFU);
  for (int dy = -3; dy <= 3; ++dy) {
    for (int dx = -3; dx <= 3; ++dx) {
      const int x = static_cast<int>(std::lround(at.x)) + dx, y = static_cast<int>(std::lround(at.y)) + dy;
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      const std::uint8_t* p = image.at(x, y);
      if (std::abs(p[0] - r) < 40 && std::abs(p[1] - g) < 40 && std::abs(p[2] - b) < 40) return true;
    }
  }
  return false;
}

TEST_F(Fleets, ComparisonFiguresShowOneCurvePerControllerInItsColour) {
  // Three dives whose depths stay metres apart, so each curve has pixels of its own.
  std::vector<telemetry::Telemetry> runs(3, testing::synthetic_dive(60.0, 10.0));
  for (std::size_t k = 0; k < runs.size(); ++k) {
    for (auto& s : runs[k].samples) s.z += 4.0 * static_cast<double>(k);
  }
  std::vector<ComparedRun> compared;
  for (std::size_t k = 0; k < runs.size(); ++k) compared.push_back({"run" + std::to_string(k), &runs[k]});
  const auto dir = testing::artifact_dir() / "comparison_figures";
  std::filesystem::create_directories(dir);
  const auto figures = write_comparison_figures(compared, dir);
  ASSERT_EQ(figures.size(), 5U);
  for (const auto& figure : figures) {
    const Image image = testing::read_png(figure.file);
    EXPECT_EQ(image.width, 1600) << figure.file;
    EXPECT_EQ(image.height, 900) << figure.file;
    EXPECT_EQ(figure.run_colours.size(), 3U);
  }
  const auto& depth = figures.front();
  EXPECT_EQ(depth.file.filename(), "compare_depth.png");
  const Image image = testing::read_png(depth.file);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    int hits = 0, tried = 0;
    for (std::size_t i = 50; i < runs[k].samples.size(); i += 50, ++tried) {
      const auto& s = runs[k].samples[i];
      hits += curve_near(image, depth.panel, s.t, s.z, depth.run_colours[k]) ? 1 : 0;
    }
    EXPECT_EQ(hits, tried) << "run " << k << "'s curve in its colour";
    // And not in another run's colour: the curves are told apart by colour.
    const auto& s = runs[k].samples[300];
    EXPECT_FALSE(curve_near(image, depth.panel, s.t, s.z, depth.run_colours[(k + 1) % 3])) << "run " << k;
  }
}

}  // namespace
}  // namespace divesim::render
