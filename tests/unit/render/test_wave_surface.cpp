// The rendered sea surface follows the physics' waves: the mesh heights and slopes are the wave field's
// (engine/sim/env/wave_field), and in pixels a wavy surface differs from the calm one, comes back after
// one wave period and has moved half a period later.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gl_test_context.hpp"
#include "image_analysis.hpp"
#include "render/framebuffer.hpp"
#include "render/image_file.hpp"
#include "render/scene_renderer.hpp"
#include "render/wave_surface.hpp"
#include "render_hooks.hpp"
#include "synthetic_telemetry.hpp"
#include "world/random.hpp"
#include "world/wave_field.hpp"

namespace divesim::render {
namespace {

using testing::Image;

std::vector<SurfaceWave> as_surface(const world::WaveField& field) {
  std::vector<SurfaceWave> waves;
  for (const auto& c : field.components())
    waves.push_back({c.amplitude, c.omega, c.wavenumber, c.direction, c.phase});
  return waves;
}

TEST(WaveSurface, HeightsAndSlopesAreThePhysicsWaveField) {
  // A JONSWAP-like irregular sea from the physics' own sampler plus a crossing regular wave.
  world::Rng rng(7);
  world::IrregularSeaParams sea;
  sea.spectrum.significant_height = 1.5;
  sea.spectrum.peak_period = 7.0;
  sea.direction = 0.4;
  sea.components = 40;
  std::vector<world::WaveComponent> components =
      world::sample_components(world::WaveSpectrum(sea.spectrum), sea, rng);
  components.push_back(world::regular_wave(0.4, 5.0, -1.1, 0.3));
  const world::WaveField field(components);
  const auto xs = wave_grid_axis(130.0, 80.0, 16), ys = wave_grid_axis(-20.0, 80.0, 16);
  for (double t : {0.0, 12.5, 301.0}) {
    const WaveSample s = sample_waves(as_surface(field), xs, ys, t);
    for (std::size_t j = 0; j < ys.size(); ++j) {
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const std::size_t p = j * xs.size() + i;
        EXPECT_NEAR(s.elevation[p], field.elevation(xs[i], ys[j], t), 1e-9);
        const double h = 1e-4;
        EXPECT_NEAR(s.slope_x[p],
                    (field.elevation(xs[i] + h, ys[j], t) - field.elevation(xs[i] - h, ys[j], t)) / (2 * h),
                    1e-6);
        EXPECT_NEAR(s.slope_y[p],
                    (field.elevation(xs[i], ys[j] + h, t) - field.elevation(xs[i], ys[j] - h, t)) / (2 * h),
                    1e-6);
      }
    }
  }
}

TEST(WaveSurface, GridIsFineAtTheCentreAndReachesTheEdges) {
  const auto axis = wave_grid_axis(10.0, 400.0, 96);
  ASSERT_EQ(axis.size(), 97U);
  EXPECT_DOUBLE_EQ(axis.front(), -390.0);
  EXPECT_DOUBLE_EQ(axis.back(), 410.0);
  EXPECT_DOUBLE_EQ(axis[48], 10.0);
  EXPECT_LT(axis[49] - axis[48], 0.2);   // at the vehicle
  EXPECT_GT(axis[96] - axis[95], 15.0);  // deep in the fog
}

class WaveSurfacePixels : public ::testing::Test {
 protected:
  static constexpr int kWidth = 320, kHeight = 180;
  static constexpr double kPeriod = 5.0;  // [s]: a 39 m wave
  void SetUp() override { testing::ensure_gl(); }

  // The scene from 7 m below the surface, looking up and ahead at it; vehicle and marks hidden so only
  // water and surface are in the picture. Same animation time (ripples) in every frame: only the sim
  // time, which drives the waves, changes.
  Image look_up(const std::vector<SurfaceWave>& waves, double t, const char* artifact) {
    SceneOptions options;
    options.waves = waves;
    SceneRenderer scene(options);
    testing::leave_out_marks_and_vehicle(scene);
    Framebuffer framebuffer(kWidth, kHeight, 0);
    const telemetry::Telemetry telemetry = testing::still_vehicle(8.0, 0.0);
    const Timeline timeline(telemetry);
    SceneInput input;
    input.timeline = &timeline;
    input.now = timeline.at(0.5);
    input.now.t = t;
    input.camera = {Eigen::Vector3d(0.0, 0.0, 7.0), Eigen::Vector3d(12.0, 0.0, 0.0),
                    Eigen::Vector3d(0.0, 0.0, -1.0), 1.0};
    input.animation_time_s = 3.0;
    input.width = kWidth;
    input.height = kHeight;
    framebuffer.bind_for_drawing();
    scene.draw(input);
    framebuffer.resolve();
    Image image{kWidth, kHeight, {}};
    framebuffer.read_rgb(image.rgb);
    write_png(testing::artifact_dir() / artifact, kWidth, kHeight, image.rgb);
    return image;
  }
};

TEST_F(WaveSurfacePixels, TheSurfaceMovesWithTheWavesAndRepeatsEachPeriod) {
  // A 0.6 m regular wave travelling north, toward the camera's view direction.
  const std::vector<SurfaceWave> waves =
      as_surface(world::WaveField({world::regular_wave(0.6, kPeriod, 0.0, 0.0)}));
  const Image calm = look_up({}, 10.0, "surface_calm.png");
  const Image wavy = look_up(waves, 10.0, "surface_waves_t10.png");
  const Image half = look_up(waves, 10.0 + 0.5 * kPeriod, "surface_waves_half_period.png");
  const Image full = look_up(waves, 10.0 + kPeriod, "surface_waves_full_period.png");
  // The upper half of the frame is the surface (the camera looks up at 30 degrees above level).
  const auto surface_pixels = static_cast<std::size_t>(kWidth * kHeight / 2);
  EXPECT_GT(testing::differing_pixels(calm, wavy, 0, 0, kWidth, kHeight / 2), surface_pixels / 5)
      << "the waves do not show on the surface";
  EXPECT_GT(testing::differing_pixels(wavy, half, 0, 0, kWidth, kHeight / 2), surface_pixels / 5)
      << "the surface did not move in half a wave period";
  EXPECT_LT(testing::differing_pixels(wavy, full, 0, 0, kWidth, kHeight / 2), surface_pixels / 200)
      << "one wave period later the surface should be where it was";
}

}  // namespace
}  // namespace divesim::render
