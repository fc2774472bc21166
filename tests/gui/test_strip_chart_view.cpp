// The cached strip charts (gui/strip_chart_view): redrawn exactly when what they show changes, and the
// reused picture is the one a fresh drawing of the same telemetry gives. OSMesa, no display needed.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "gui/strip_chart_view.hpp"
#include "render/gl_loader.hpp"
#include "render/osmesa_context.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::gui {
namespace {

// The GL context lives for the test suite and is gone before exit: destroyed from an exit handler
// (as the renderer tests' shared one is), OSMesa reads state its own exit handlers already freed.
class ChartPicture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gl_ = new render::OsmesaContext(64, 64);
    render::load_gl(*gl_);
  }
  static void TearDownTestSuite() {
    delete gl_;
    gl_ = nullptr;
  }
  static render::OsmesaContext* gl_;
};
render::OsmesaContext* ChartPicture::gl_ = nullptr;

constexpr int kWidth = 900, kHeight = 270;  // the charts' size in a 1280x720 window

std::vector<std::uint8_t> pixels(const StripChartView& view) {
  std::vector<std::uint8_t> rgb;
  view.picture()->read_rgb(rgb);
  return rgb;
}

sim::Telemetry first_samples(const sim::Telemetry& full, std::size_t n) {
  sim::Telemetry t = full;
  t.samples.resize(n);
  return t;
}

TEST_F(ChartPicture, RedrawsOnlyWhenWhatItShowsChanges) {
  const sim::Telemetry dive = render::testing::synthetic_dive(60.0, 10.0);
  sim::Telemetry live = first_samples(dive, 300);
  StripChartOptions options;
  options.signals = {0};
  StripChartView view;
  EXPECT_EQ(view.picture(), nullptr);
  EXPECT_TRUE(view.update(live, 1, options, kWidth, kHeight));
  EXPECT_FALSE(view.update(live, 1, options, kWidth, kHeight)) << "same samples, same run: the picture stands";
  live.samples.push_back(dive.samples[300]);
  EXPECT_TRUE(view.update(live, 1, options, kWidth, kHeight)) << "a new sample";
  EXPECT_TRUE(view.update(live, 2, options, kWidth, kHeight)) << "a new run, even with as many samples";
  options.signals = {0, 1};
  EXPECT_TRUE(view.update(live, 2, options, kWidth, kHeight)) << "another signal picked";
  EXPECT_TRUE(view.update(live, 2, options, kWidth, kHeight - 20)) << "resized";
  EXPECT_EQ(view.picture()->height(), kHeight - 20);
  EXPECT_FALSE(view.update(live, 2, options, kWidth, kHeight - 20));
}

TEST_F(ChartPicture, TheReusedPictureIsTheCurrentOne) {
  const sim::Telemetry dive = render::testing::synthetic_dive(60.0, 10.0);
  StripChartOptions options;
  options.signals = {0, 1};
  StripChartView live, fresh;
  live.update(first_samples(dive, 200), 1, options, kWidth, kHeight);
  const std::vector<std::uint8_t> early = pixels(live);
  live.update(first_samples(dive, 400), 1, options, kWidth, kHeight);
  live.update(first_samples(dive, 400), 1, options, kWidth, kHeight);  // reused
  fresh.update(first_samples(dive, 400), 1, options, kWidth, kHeight);
  EXPECT_NE(pixels(live), early) << "20 s more of the dive must show";
  EXPECT_EQ(pixels(live), pixels(fresh));
}

}  // namespace
}  // namespace divesim::gui
