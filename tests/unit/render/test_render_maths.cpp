// The renderer's pure parts: axis ticks, telemetry interpolation and propeller spin, camera rigs, the
// frame left uncovered by the HUD's panels, the seabed's rings, the band where open water can show.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "control/registry.hpp"
#include "render/camera.hpp"
#include "render/hud_rows.hpp"
#include "render/open_water_band.hpp"
#include "render/seabed_rings.hpp"
#include "render/ticks.hpp"
#include "render/timeline.hpp"
#include "render/transforms.hpp"
#include "render/uncovered_area.hpp"
#include "sim/closed_loop_source.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::render {
namespace {

// How many of the rectangles hold each pixel of a width x height frame.
std::vector<int> coverage(int width, int height, const std::vector<PixelRect>& rects) {
  std::vector<int> count(static_cast<std::size_t>(width * height), 0);
  for (const PixelRect& r : rects) {
    for (int y = std::max(r.y, 0); y < std::min(r.y + r.height, height); ++y) {
      for (int x = std::max(r.x, 0); x < std::min(r.x + r.width, width); ++x)
        ++count[static_cast<std::size_t>(y * width + x)];
    }
  }
  return count;
}

TEST(UncoveredArea, CoversEveryPixelOutsideThePanelsExactlyOnce) {
  const int w = 320, h = 180;
  const std::vector<std::vector<PixelRect>> cases = {
      {},                                                          // the whole frame
      {{4, 4, 90, 50}, {236, 4, 80, 95}, {0, 128, 320, 52}},       // the HUD's layout at this size
      {{-20, -10, 60, 40}, {300, 170, 50, 50}, {10, 10, 40, 40}},  // out of the frame, overlapping
      {{0, 0, 320, 180}},                                          // nothing left
      {{100, 20, 10, 140}, {130, 60, 10, 10}, {100, 20, 10, 140}, {0, 90, 320, 1}},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto open = uncovered_area(w, h, cases[k]);
    const auto panels = coverage(w, h, cases[k]);
    const auto pieces = coverage(w, h, open);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < pieces.size(); ++i) wrong += pieces[i] != (panels[i] == 0 ? 1 : 0);
    EXPECT_EQ(wrong, 0U) << "case " << k;
    for (const PixelRect& r : open) {
      EXPECT_TRUE(r.width > 0 && r.height > 0 && r.x >= 0 && r.y >= 0 && r.x + r.width <= w &&
                  r.y + r.height <= h)
          << "case " << k;
    }
  }
}

TEST(UncoveredArea, MergesBandsIntoFewRectangles) {
  // The 720p HUD: state and controller panels in the top corners, the chart strip across the bottom.
  const auto open = uncovered_area(1280, 720, {{14, 14, 360, 203}, {946, 14, 320, 381}, {0, 513, 1280, 207}});
  EXPECT_LE(open.size(), 8U);
  const PixelRect box = bounding_rect(open);
  EXPECT_EQ(box.x, 0);
  EXPECT_EQ(box.y, 0);
  EXPECT_EQ(box.width, 1280);
  EXPECT_EQ(box.height, 513);
  EXPECT_EQ(bounding_rect({}).width, 0);
}

// The triangle's signed area [m^2] from the layout's corners (> 0: counter-clockwise), and a vertex's radius.
double triangle_area(const SeabedRingLayout& l, std::size_t first) {
  const auto x = [&](std::size_t k) { return static_cast<double>(l.corners[2 * l.indices[first + k]]); };
  const auto y = [&](std::size_t k) { return static_cast<double>(l.corners[2 * l.indices[first + k] + 1]); };
  return 0.5 * ((x(1) - x(0)) * (y(2) - y(0)) - (x(2) - x(0)) * (y(1) - y(0)));
}
double vertex_radius(const SeabedRingLayout& l, std::uint32_t v) {
  return std::hypot(static_cast<double>(l.corners[2 * v]), static_cast<double>(l.corners[2 * v + 1]));
}

TEST(SeabedRings, NearAndFarPartsMeetAtTheSplitRadiusAndTileTheDisc) {
  const double split = 130.0, outer = 800.0;
  const SeabedRingLayout l = seabed_ring_layout(split, outer);
  ASSERT_EQ(l.radii.size(), static_cast<std::size_t>(kSeabedNearRings + kSeabedFarRings));
  EXPECT_DOUBLE_EQ(l.radii[kSeabedNearRings - 1], split);
  EXPECT_DOUBLE_EQ(l.radii.back(), outer);
  for (std::size_t k = 1; k < l.radii.size(); ++k) EXPECT_GT(l.radii[k], l.radii[k - 1]);
  ASSERT_EQ(l.indices.size() % 3, 0U);
  ASSERT_GT(l.near_index_count, 0U);
  ASSERT_LT(l.near_index_count, l.indices.size());
  // Every near triangle lies within the split radius, every far one outside it (float corners: 1e-3 m).
  for (std::size_t i = 0; i < l.indices.size(); ++i) {
    const double r = vertex_radius(l, l.indices[i]);
    if (i < l.near_index_count) {
      EXPECT_LE(r, split + 1e-3) << "near index " << i;
    } else {
      EXPECT_GE(r, split - 1e-3) << "far index " << i;
    }
  }
  // No gap, no overlap: the triangles' areas add up to the polygons' (the near part's to the polygon at
  // the split radius, all to the one at the outer radius), all wound alike and none degenerate.
  const auto polygon_area = [](double r) {
    return 0.5 * kSeabedSectors * r * r * std::sin(2.0 * std::numbers::pi / kSeabedSectors);
  };
  double near_area = 0.0, all_area = 0.0;
  for (std::size_t i = 0; i < l.indices.size(); i += 3) {
    const double a = triangle_area(l, i);
    EXPECT_GT(a, 0.0) << "triangle " << i / 3;
    (i < l.near_index_count ? near_area : all_area) += a;
  }
  all_area += near_area;
  EXPECT_NEAR(near_area / polygon_area(split), 1.0, 1e-5);
  EXPECT_NEAR(all_area / polygon_area(outer), 1.0, 1e-5);
  // seabed_reach: the outer polygon's edges pass no nearer to the centre than it (to float precision).
  const std::size_t last_ring = 1 + (l.radii.size() - 1) * kSeabedSectors;
  for (std::size_t s = 0; s < kSeabedSectors; ++s) {
    const std::uint32_t a = static_cast<std::uint32_t>(last_ring + s);
    const std::uint32_t b = static_cast<std::uint32_t>(last_ring + (s + 1) % kSeabedSectors);
    const auto at = [&](std::size_t i) { return static_cast<double>(l.corners[i]); };
    const double mid_x = 0.5 * (at(2 * a) + at(2 * b)), mid_y = 0.5 * (at(2 * a + 1) + at(2 * b + 1));
    EXPECT_NEAR(std::hypot(mid_x, mid_y), seabed_reach(outer), 1e-3) << "edge " << s;
  }
}

TEST(SeabedRings, SplitRadiusIsWhereTheFloorIsTheFadesEndAway) {
  EXPECT_DOUBLE_EQ(ring_radius_at_distance(140.0, 0.0), 140.0);
  EXPECT_NEAR(ring_radius_at_distance(130.0, 50.0), 120.0, 1e-9);  // 50-120-130
  EXPECT_DOUBLE_EQ(ring_radius_at_distance(100.0, 150.0), 0.0);    // the floor itself is further
  // The layout keeps a usable split: at least 1 m, at most half the outer radius.
  EXPECT_DOUBLE_EQ(seabed_ring_layout(0.0, 800.0).radii[kSeabedNearRings - 1], 1.0);
  EXPECT_DOUBLE_EQ(seabed_ring_layout(600.0, 800.0).radii[kSeabedNearRings - 1], 400.0);
}

// A seabed 30 m deep reaching 790 m, waves up to 0.9 m over a surface reaching 380 m, the band at 860 m.
OpenWaterBounds sea_30m_deep() {
  OpenWaterBounds b;
  b.seabed_z = 30.0;
  b.seabed_reach = 790.0;
  b.surface_reach = 380.0;
  b.surface_lift = 0.9;
  b.band_radius = 860.0;
  return b;
}

TEST(OpenWaterBand, EveryRayAboveOrBelowItMeetsTheSurfaceOrTheSeabedWithinReach) {
  const OpenWaterBounds b = sea_30m_deep();
  const Eigen::Vector3d eye(12.0, -4.0, 6.0);
  const auto band = open_water_band(eye, b);
  ASSERT_TRUE(band.has_value());
  EXPECT_DOUBLE_EQ(band->radius, 860.0);
  EXPECT_LT(band->top_z, eye.z());
  EXPECT_GT(band->bottom_z, eye.z());
  // Slopes (rise over run) of the rays through the band's top and bottom edges, and just beyond them.
  const double up = (eye.z() - band->top_z) / band->radius, down = (band->bottom_z - eye.z()) / band->radius;
  for (const double s : {up, 1.01 * up, 3.0 * up}) {
    EXPECT_LE((eye.z() + b.surface_lift) / s, b.surface_reach);  // passes the crests' level within reach
  }
  for (const double s : {down, 1.01 * down, 3.0 * down})
    EXPECT_LE((b.seabed_z - eye.z()) / s, b.seabed_reach);
  // The band is not much wider than it needs to be (its margin is 10 %).
  EXPECT_NEAR(up * b.surface_reach / (eye.z() + b.surface_lift), 1.1, 1e-12);
  EXPECT_NEAR(down * b.seabed_reach / (b.seabed_z - eye.z()), 1.1, 1e-12);
}

TEST(OpenWaterBand, NoneWhenTheCameraIsNotBetweenSurfaceAndSeabed) {
  OpenWaterBounds b = sea_30m_deep();
  EXPECT_FALSE(open_water_band(Eigen::Vector3d(0, 0, -2.0), b).has_value());  // above the water
  EXPECT_FALSE(open_water_band(Eigen::Vector3d(0, 0, 0.5), b).has_value());   // among the waves
  EXPECT_FALSE(open_water_band(Eigen::Vector3d(0, 0, 31.0), b).has_value());  // under the seabed
  b.surface_reach = -5.0;                                                     // outside the surface's square
  EXPECT_FALSE(open_water_band(Eigen::Vector3d(0, 0, 6.0), b).has_value());
}

TEST(Ticks, LandOnNiceNumbersCoveringTheRange) {
  const auto t = nice_ticks(0.3, 9.7, 5);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 10.0);
  ASSERT_EQ(t.values.size(), 6U);
  EXPECT_DOUBLE_EQ(t.values[3], 6.0);
  const auto small = nice_ticks(-0.013, 0.041, 5);
  EXPECT_DOUBLE_EQ(small.step, 0.02);  // 0.054 / 5 = 0.0108: the next nice step up
  EXPECT_LE(small.lo, -0.013);
  EXPECT_GE(small.hi, 0.041);
  EXPECT_DOUBLE_EQ(nice_ticks(0, 600, 10).step, 100.0);
  EXPECT_DOUBLE_EQ(nice_ticks(0, 25, 10).step, 2.5);
}

TEST(Ticks, DegenerateRangeIsWidened) {
  const auto t = nice_ticks(5.0, 5.0, 4);
  EXPECT_LT(t.lo, 5.0);
  EXPECT_GT(t.hi, 5.0);
  const auto nan = nice_ticks(std::nan(""), 1.0, 4);
  EXPECT_TRUE(std::isfinite(nan.lo) && std::isfinite(nan.hi));
}

TEST(Ticks, LabelsUseTheDecimalsTheStepNeeds) {
  EXPECT_EQ(format_tick(10.0, 5.0), "10");
  EXPECT_EQ(format_tick(0.25, 0.25), "0.25");
  EXPECT_EQ(format_tick(-2.5, 2.5), "-2.5");
  EXPECT_EQ(format_tick(-1e-17, 0.5), "0.0");
}

TEST(Timeline, InterpolatesBetweenSamplesAndClampsOutside) {
  const auto telemetry = testing::synthetic_dive(10.0, 10.0);
  const Timeline timeline(telemetry);
  const auto& a = telemetry.samples[31];
  const auto& b = telemetry.samples[32];
  const auto mid = timeline.at(0.5 * (a.t + b.t));
  EXPECT_NEAR(mid.z, 0.5 * (a.z + b.z), 1e-12);
  EXPECT_NEAR(mid.pitch, 0.5 * (a.pitch + b.pitch), 1e-12);
  EXPECT_NEAR(mid.signals[0], 0.5 * (a.signals[0] + b.signals[0]), 1e-12);
  EXPECT_DOUBLE_EQ(timeline.at(-5.0).z, telemetry.samples.front().z);
  EXPECT_DOUBLE_EQ(timeline.at(99.0).z, telemetry.samples.back().z);
  EXPECT_EQ(timeline.index_at(3.2), 32U);
  EXPECT_NEAR(timeline.max_depth(), 10.0, 1e-12);  // the reference is the deepest point
}

TEST(Timeline, YawInterpolatesTheShortWayRound) {
  auto telemetry = testing::still_vehicle(5.0, 0.0);
  telemetry.samples[0].yaw = std::numbers::pi - 0.1;
  telemetry.samples[1].yaw = -std::numbers::pi + 0.1;
  const Timeline timeline(telemetry);
  EXPECT_NEAR(std::abs(timeline.at(0.5).yaw), std::numbers::pi, 1e-12);
}

TEST(Timeline, PropellerSpinsWithThrustInVideoTime) {
  auto telemetry = testing::still_vehicle(5.0, 0.0);
  for (auto& s : telemetry.samples) s.thrust = 10.0;  // the reference thrust: 1.5 rev per video second
  const Timeline realtime(telemetry, 1.0);
  EXPECT_NEAR(realtime.propeller_angle(1.0), 2.0 * std::numbers::pi * 1.5, 1e-9);
  const Timeline fast(telemetry, 10.0);  // 10 sim seconds per video second: 10x slower per sim second
  EXPECT_NEAR(fast.propeller_angle(1.0), 2.0 * std::numbers::pi * 0.15, 1e-9);
  for (auto& s : telemetry.samples) s.thrust = 0.0;
  EXPECT_DOUBLE_EQ(Timeline(telemetry).propeller_angle(1.0), 0.0);
}

TEST(Timeline, RejectsEmptyOrNonIncreasingTelemetry) {
  telemetry::Telemetry empty;
  EXPECT_THROW(Timeline{empty}, std::invalid_argument);
  auto telemetry = testing::still_vehicle(5.0, 0.0);
  telemetry.samples[1].t = 0.0;
  EXPECT_THROW(Timeline{telemetry}, std::invalid_argument);
}

TEST(Camera, ParsesEveryModeName) {
  for (auto mode : {CameraMode::chase, CameraMode::side, CameraMode::orbit, CameraMode::fixed}) {
    EXPECT_EQ(parse_camera_mode(to_string(mode)), mode);
  }
  EXPECT_FALSE(parse_camera_mode("top"));
}

TEST(Camera, SideViewLooksAlongMinusYWithDepthDownAndNorthToTheRight) {
  telemetry::Sample s;
  s.x = 10;
  s.z = 7;
  CameraSettings settings;
  settings.mode = CameraMode::side;
  const auto pose = camera_pose(settings, s);
  const Eigen::Matrix4f view = look_at(pose.eye, pose.target, pose.up);
  // A point north of the vehicle appears to the right, a deeper one below.
  const Eigen::Vector4f north = view * Eigen::Vector4f(11, 0, 7, 1);
  const Eigen::Vector4f deeper = view * Eigen::Vector4f(10, 0, 8, 1);
  EXPECT_GT(north.x(), 0.5F);
  EXPECT_LT(deeper.y(), -0.5F);
  EXPECT_LT(north.z(), 0.0F);  // in front of the camera
}

TEST(Camera, ChaseCameraIsBehindAndAboveTheVehicle) {
  telemetry::Sample s;
  s.z = 20;
  s.yaw = std::numbers::pi / 2;  // heading east
  CameraSettings settings;
  const auto pose = camera_pose(settings, s);
  EXPECT_LT(pose.eye.y(), -5.0);  // west of it
  EXPECT_LT(pose.eye.z(), 20.0);  // above it
}

TEST(Transforms, BodyToNedFollowsFossenZyx) {
  // Nose up by 10 degrees: the body x axis points north and up (negative z).
  const Eigen::Matrix3d r = body_to_ned(0.0, 10.0 * std::numbers::pi / 180.0, 0.0);
  const Eigen::Vector3d nose = r * Eigen::Vector3d::UnitX();
  EXPECT_GT(nose.x(), 0.98);
  EXPECT_LT(nose.z(), -0.17);
}

}  // namespace
}  // namespace divesim::render

namespace divesim::render {
namespace {

// The HUD's regular font (DejaVu Sans at the 720p size, the HUD's glyph ranges), without a GL context:
// only its metrics are needed.
class HudFont {
 public:
  HudFont() {
    context_ = ImGui::CreateContext();
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2027, 0};
    ImFontConfig config;
    font_ = ImGui::GetIO().Fonts->AddFontFromFileTTF("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                                     kHudFontPx, &config, ranges);
    ImGui::GetIO().Fonts->Build();
  }
  ~HudFont() { ImGui::DestroyContext(context_); }
  float width(const std::string& t) const {
    return font_->CalcTextSizeA(font_->FontSize, 1e9F, 0.0F, t.c_str()).x;
  }
  bool loaded() const { return font_ != nullptr; }

 private:
  ImGuiContext* context_;
  ImFont* font_;
};

// A run's telemetry for a registered controller: its parameters as gains, its signals, and what it
// declares about them; one sample with long values.
telemetry::Telemetry controller_telemetry(const std::string& name, telemetry::Sample& now) {
  telemetry::Telemetry t;
  t.controller = name;
  const auto c = control::create_controller(name);
  for (const auto& p : c->parameters()) t.gains[p.name] = c->get(p.name) - 1.0 / 3.0;
  for (const auto& s : c->signals()) t.signal_names.push_back(s.name + "[" + s.unit + "]");
  sim::describe_controller(*c, t);
  now.signals.assign(t.signal_names.size(), -12345.678);
  return t;
}

TEST(HudControllerPanel, EveryLabelAndValueFitsItsColumnAndNoFlagIsListed) {
  const HudFont font;
  ASSERT_TRUE(font.loaded());
  for (const auto& d : control::registered_controllers()) {
    telemetry::Sample now;
    const telemetry::Telemetry t = controller_telemetry(d.name, now);
    const auto rows = controller_rows(t, now);
    ASSERT_GT(rows.size(), 3u) << d.name;
    for (const HudRow& row : rows) {
      // Whole, without the ellipsis the panel would add: the readable label fits its column.
      const float room = row.value.empty() ? kControllerPanelWidth - 2 * kPanelPad : kControllerLabelWidth;
      EXPECT_LE(font.width(row.label), room) << d.name << ": '" << row.label << "'";
      EXPECT_EQ(fit_text(row.label, room, [&](const std::string& s) { return font.width(s); }), row.label);
      EXPECT_LE(font.width(row.value), kControllerValueWidth) << d.name << ": '" << row.value << "'";
      EXPECT_EQ(row.label.find("inner."), std::string::npos) << d.name;
      EXPECT_EQ(row.label.find("outer."), std::string::npos) << d.name;
    }
    // No flag, parameter or signal, is listed.
    for (const std::string& flag : t.flags) {
      const std::string shown =
          readable_name(flag.substr(flag.rfind('.') == std::string::npos ? 0 : flag.rfind('.') + 1));
      for (const HudRow& row : rows) EXPECT_NE(row.label, shown) << d.name << " lists the flag " << flag;
    }
  }
}

TEST(HudControllerPanel, CascadeRowsAreGroupedUnderTheirLoopAndExplainingSignalsComeFirst) {
  telemetry::Sample now;
  const telemetry::Telemetry t = controller_telemetry("fuzzy_mrac", now);
  const auto rows = controller_rows(t, now);
  std::vector<std::string> labels;
  for (const auto& r : rows) labels.push_back(r.label);
  const auto outer = std::find(labels.begin(), labels.end(), "outer loop");
  const auto inner = std::find(labels.begin(), labels.end(), "inner loop");
  ASSERT_NE(outer, labels.end());
  ASSERT_NE(inner, labels.end());
  EXPECT_LT(outer, inner);
  // ϑ1..ϑ3, the MIT rule's adaptive gains, are the inner loop's explaining signals.
  for (const char* g : {"\xCF\x91"
                        "1",
                        "\xCF\x91"
                        "2",
                        "\xCF\x91"
                        "3"})
    EXPECT_NE(std::find(inner, labels.end(), g), labels.end()) << g;
  EXPECT_EQ(std::find(labels.begin(), labels.end(), "freeze_when_saturated"), labels.end());
  EXPECT_EQ(readable_name("vartheta1_0"),
            "\xCF\x91"
            "1(0)");
  EXPECT_EQ(readable_name("theta_f_dot"), "\xCE\xB8_f'");
  EXPECT_EQ(readable_name("z_tilde"), "z~");
  EXPECT_EQ(readable_name("hat_M_uw"), "M_uw^");
}

}  // namespace
}  // namespace divesim::render
