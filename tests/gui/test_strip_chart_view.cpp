// The cached strip charts (gui/strip_chart_view): redrawn exactly when what they show changes, and the
// reused picture is the one a fresh drawing of the same telemetry gives. OSMesa, no display needed.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "gui/strip_chart_view.hpp"
#include "suite_gl_test.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::gui {
namespace {

class ChartPicture : public SuiteGlTest {};

constexpr int kChartsWidth = 900, kChartsHeight = 270;  // the charts' size in a 1280x720 window

std::vector<std::uint8_t> pixels(const StripChartView& view) {
  std::vector<std::uint8_t> rgb;
  view.picture()->read_rgb(rgb);
  return rgb;
}

telemetry::Telemetry first_samples(const telemetry::Telemetry& full, std::size_t n) {
  telemetry::Telemetry t = full;
  t.samples.resize(n);
  return t;
}

TEST_F(ChartPicture, RedrawsOnlyWhenWhatItShowsChanges) {
  const telemetry::Telemetry dive = render::testing::synthetic_dive(60.0, 10.0);
  telemetry::Telemetry live = first_samples(dive, 300);
  StripChartOptions options;
  options.signals = {0};
  StripChartView view;
  EXPECT_EQ(view.picture(), nullptr);
  EXPECT_TRUE(view.update(live, 1, options, kChartsWidth, kChartsHeight, 0.0));
  EXPECT_FALSE(view.update(live, 1, options, kChartsWidth, kChartsHeight, 1.0))
      << "same samples, same run: the picture stands";
  live.samples.push_back(dive.samples[300]);
  EXPECT_TRUE(view.update(live, 1, options, kChartsWidth, kChartsHeight, 2.0)) << "a new sample";
  EXPECT_TRUE(view.update(live, 2, options, kChartsWidth, kChartsHeight, 2.0))
      << "a new run, even with as many samples";
  options.signals = {0, 1};
  EXPECT_TRUE(view.update(live, 2, options, kChartsWidth, kChartsHeight, 2.0)) << "another signal picked";
  EXPECT_TRUE(view.update(live, 2, options, kChartsWidth, kChartsHeight - 20, 2.0)) << "resized";
  EXPECT_EQ(view.picture()->height(), kChartsHeight - 20);
  EXPECT_FALSE(view.update(live, 2, options, kChartsWidth, kChartsHeight - 20, 3.0));
}

TEST_F(ChartPicture, NewSamplesAloneRedrawAtMostFifteenTimesAWallSecond) {
  // Faster than real time every frame brings samples: they wait for 1/15 s after the last redraw.
  const telemetry::Telemetry dive = render::testing::synthetic_dive(60.0, 10.0);
  const StripChartOptions options;
  StripChartView view;
  EXPECT_TRUE(view.update(first_samples(dive, 100), 1, options, kChartsWidth, kChartsHeight, 10.0));
  EXPECT_FALSE(view.update(first_samples(dive, 110), 1, options, kChartsWidth, kChartsHeight, 10.03));
  EXPECT_FALSE(view.update(first_samples(dive, 120), 1, options, kChartsWidth, kChartsHeight, 10.06));
  EXPECT_TRUE(view.update(first_samples(dive, 120), 1, options, kChartsWidth, kChartsHeight, 10.07))
      << "then the latest show";
  EXPECT_TRUE(view.update(first_samples(dive, 130), 1, options, kChartsWidth, kChartsHeight, 10.071, true))
      << "for a screenshot";
  EXPECT_TRUE(view.update(first_samples(dive, 1), 2, options, kChartsWidth, kChartsHeight, 10.08))
      << "a new run at once";
}

TEST_F(ChartPicture, TheReusedPictureIsTheCurrentOne) {
  const telemetry::Telemetry dive = render::testing::synthetic_dive(60.0, 10.0);
  StripChartOptions options;
  options.signals = {0, 1};
  StripChartView live, fresh;
  live.update(first_samples(dive, 200), 1, options, kChartsWidth, kChartsHeight, 0.0);
  const std::vector<std::uint8_t> early = pixels(live);
  live.update(first_samples(dive, 400), 1, options, kChartsWidth, kChartsHeight, 1.0);
  live.update(first_samples(dive, 400), 1, options, kChartsWidth, kChartsHeight, 2.0);  // reused
  fresh.update(first_samples(dive, 400), 1, options, kChartsWidth, kChartsHeight, 0.0);
  EXPECT_NE(pixels(live), early) << "20 s more of the dive must show";
  EXPECT_EQ(pixels(live), pixels(fresh));
}

}  // namespace
}  // namespace divesim::gui
