// Every run gets the figure set; each figure is a picture with the series drawn in their colours.
#include <gtest/gtest.h>

#include <set>

#include "gl_test_context.hpp"
#include "image_analysis.hpp"
#include "render/plots.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::render {
namespace {

namespace fs = std::filesystem;

using testing::read_png;

// Pixels close to a colour (anti-aliasing blends the edges, so the line cores are what is counted).
std::size_t count_colour(const testing::Image& image, int r, int g, int b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    if (std::abs(image.rgb[i] - r) < 30 && std::abs(image.rgb[i + 1] - g) < 30 && std::abs(image.rgb[i + 2] - b) < 30) {
      ++n;
    }
  }
  return n;
}

TEST(Plots, WritesTheThesisFigureSetWithTheSeriesDrawn) {
  testing::ensure_gl();
  const auto dir = testing::artifact_dir() / "plots";
  fs::remove_all(dir);
  const auto telemetry = testing::synthetic_dive(300.0, 10.0);
  const auto written = write_plots(telemetry, dir);
  std::set<std::string> names;
  for (const auto& path : written) names.insert(path.filename().string());
  for (const char* expected : {"depth.png", "pitch.png", "heave_rate.png", "stern_plane.png", "speed.png",
                               "trajectory_xz.png", "trajectory_xy.png", "signals.png"}) {
    EXPECT_TRUE(names.count(expected)) << expected;
  }
  EXPECT_FALSE(names.count("rudder.png")) << "no rudder figure when the rudder never moves";

  const auto depth = read_png(dir / "depth.png");
  ASSERT_EQ(depth.width, 1600);
  ASSERT_EQ(depth.height, 900);
  EXPECT_GT(count_colour(depth, 255, 255, 255), 1600U * 900U / 2U);  // white paper
  EXPECT_GT(count_colour(depth, 0, 114, 178), 1500U);               // the depth curve (blue)
  EXPECT_GT(count_colour(depth, 213, 94, 0), 800U);                  // the dashed reference (vermillion)
  EXPECT_GT(count_colour(depth, 20, 20, 20), 3000U);                 // axes, ticks, numbers, labels
  const auto signals = read_png(dir / "signals.png");
  EXPECT_GT(count_colour(signals, 0, 114, 178), 1000U);
  EXPECT_GT(count_colour(signals, 213, 94, 0), 1000U);
}

TEST(Plots, RudderFigureAppearsWhenTheRudderIsUsed) {
  testing::ensure_gl();
  const auto dir = testing::artifact_dir() / "plots_rudder";
  fs::remove_all(dir);
  auto telemetry = testing::still_vehicle(5.0, 0.0);
  for (auto& s : telemetry.samples) s.rudder = s.rudder_cmd = 0.4;
  const auto written = write_plots(telemetry, dir);
  EXPECT_TRUE(fs::exists(dir / "rudder.png"));
  EXPECT_FALSE(fs::exists(dir / "signals.png"));  // no controller signals recorded
}

}  // namespace
}  // namespace divesim::render
