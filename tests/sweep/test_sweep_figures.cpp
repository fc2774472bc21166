// The sweep's envelope figures: the pooled bands are the per-disturbance bands combined, the PNGs
// have the size asked for, and in them the bands are painted where the envelope data puts them (a
// column of pixels read back and classified by colour). `divesim sweep` writes both figures.
#include <gtest/gtest.h>
#include <stb_image.h>  // implementation in Debian's libstb

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "render/envelope_figures.hpp"
#include "sweep/plan.hpp"
#include "sweep/sweep_test_support.hpp"
#include "unit/render/gl_test_context.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

namespace fs = std::filesystem;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::array<int, 3> at(int x, int y) const {
    const auto* p =
        &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
             3];
    return {p[0], p[1], p[2]};
  }
};

Image load(const fs::path& file) {
  Image image;
  int channels = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> data(
      stbi_load(file.c_str(), &image.width, &image.height, &channels, 3), &stbi_image_free);
  if (!data) return image;
  image.rgb.assign(data.get(), data.get() + static_cast<std::size_t>(image.width * image.height * 3));
  return image;
}

// The first controller's colour (Okabe-Ito blue) mixed with white as the figure's bands are.
std::array<int, 3> tint(float amount) {
  const float blue[3] = {0.0F, 114.0F / 255.0F, 178.0F / 255.0F};
  std::array<int, 3> c{};
  for (int i = 0; i < 3; ++i)
    c[static_cast<std::size_t>(i)] =
        static_cast<int>(std::lround(255.0F * (1.0F - amount * (1.0F - blue[i]))));
  return c;
}

bool near(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::abs(a[i] - b[i]) > 6) return false;
  }
  return true;
}

sweep::SweepPlan small_plan() {
  return sweep::plan_of(testing::small_sweep());
}

TEST(SweepFigures, AControllersEnvelopePoolsItsRunsOfEveryDisturbance) {
  const sweep::SweepPlan plan = small_plan();
  const auto& records = testing::small_sweep_records();
  for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
    const sweep::Envelope pooled = render::controller_envelope(plan, records, c, 0);
    EXPECT_EQ(pooled.runs, plan.disturbances.size() * static_cast<std::size_t>(plan.samples));
    std::vector<sweep::Envelope> cases;
    for (std::size_t d = 0; d < plan.disturbances.size(); ++d) {
      cases.push_back(
          sweep::case_envelope(plan, records, (c * plan.manoeuvres.size()) * plan.disturbances.size() + d));
    }
    for (std::size_t k = 0; k < pooled.t.size(); ++k) {
      double lo = 1e300, hi = -1e300;
      for (const auto& e : cases) {
        lo = std::min(lo, e.depth.min[k]);
        hi = std::max(hi, e.depth.max[k]);
      }
      EXPECT_DOUBLE_EQ(pooled.depth.min[k], lo) << "t = " << pooled.t[k];
      EXPECT_DOUBLE_EQ(pooled.depth.max[k], hi) << "t = " << pooled.t[k];
      EXPECT_DOUBLE_EQ(pooled.reference[k], cases[0].reference[k]);
    }
  }
}

TEST(SweepFigures, TheBandsArePaintedWhereTheEnvelopeSays) {
  render::testing::ensure_gl();
  const sweep::SweepPlan plan = small_plan();
  const auto& records = testing::small_sweep_records();
  testing::TempDir dir;
  const auto figures = render::write_envelope_figures(plan, records, dir.path());
  ASSERT_EQ(figures.size(), 2U);
  EXPECT_EQ(figures[0].file, dir / "envelope_depth.png");
  EXPECT_EQ(figures[1].file, dir / "envelope_pitch.png");
  for (const auto& f : figures) {
    const Image image = load(f.file);
    EXPECT_EQ(image.width, 1200) << f.file;  // two controllers: the 1200 px minimum
    EXPECT_EQ(image.height, 560) << f.file;  // one manoeuvre
    ASSERT_EQ(f.panels.size(), 2U);
  }
  fs::copy_file(figures[0].file, render::testing::artifact_dir() / "sweep_envelope_depth.png",
                fs::copy_options::overwrite_existing);

  // The first controller's depth panel, at the time where its min-max band is widest.
  const Image image = load(figures[0].file);
  const render::ChartFrame& frame = figures[0].panels[0];
  const sweep::Envelope e = render::controller_envelope(plan, records, 0, 0);
  std::size_t k = 1;
  for (std::size_t i = 1; i + 1 < e.t.size(); ++i) {
    if (e.depth.max[i] - e.depth.min[i] > e.depth.max[k] - e.depth.min[k]) k = i;
  }
  const int x = static_cast<int>(std::lround(frame.to_screen(e.t[k], 0.0).x));
  auto row = [&](double depth) { return frame.to_screen(e.t[k], depth).y; };
  const float y_min = row(e.depth.min[k]), y_max = row(e.depth.max[k]);  // inverted axis: min is higher up
  const float y_p05 = row(e.depth.p05[k]), y_p95 = row(e.depth.p95[k]);
  ASSERT_GT(y_max - y_min, 20.0F) << "too narrow a band to check at t = " << e.t[k];

  int inner = 0, outer = 0;
  for (int y = static_cast<int>(frame.plot_min.y) + 2; y < static_cast<int>(frame.plot_max.y) - 2; ++y) {
    const auto pixel = image.at(x, y);
    const auto fy = static_cast<float>(y);
    const bool is_inner = near(pixel, tint(0.5F));
    const bool is_outer = near(pixel, tint(0.22F));
    // Neighbouring intervals slope, so a pixel column may see a band up to a few pixels beyond its value.
    if (is_inner) {
      ++inner;
      EXPECT_TRUE(fy >= y_p05 - 4.0F && fy <= y_p95 + 4.0F)
          << "5-95 % colour at y = " << y << ", band " << y_p05 << ".." << y_p95;
    }
    if (is_outer) {
      ++outer;
      EXPECT_TRUE(fy >= y_min - 4.0F && fy <= y_max + 4.0F)
          << "min-max colour at y = " << y << ", band " << y_min << ".." << y_max;
    }
  }
  // Most of each band's height carries its colour (the median line crosses the inner one).
  EXPECT_GT(inner, static_cast<int>(0.6F * (y_p95 - y_p05)) - 4);
  EXPECT_GT(outer + inner, static_cast<int>(0.8F * (y_max - y_min)) - 4);
  EXPECT_GT(outer, 0);
}

TEST(SweepFigures, DivesimSweepWritesBothFigures) {
  testing::TempDir dir;
  const fs::path out = dir / "out";
  const std::string command = std::string("'") + DIVESIM_EXE + "' sweep '" +
                              testing::sweep_data("small_sweep.toml").string() + "' -o '" + out.string() +
                              "' -q > '" + (dir / "stdout").string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::read_file(dir / "stdout");
  EXPECT_NE(testing::read_file(dir / "stdout").find("figures envelope_depth.png envelope_pitch.png"),
            std::string::npos);
  for (const char* name : {"envelope_depth.png", "envelope_pitch.png"}) {
    const Image image = load(out / name);
    EXPECT_EQ(image.width, 1200) << name;
    EXPECT_EQ(image.height, 560) << name;
  }
}

}  // namespace
}  // namespace divesim
