// The 3D view's mouse adjustments keep the rig's target and distance rules.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gui/view_camera.hpp"

namespace divesim::gui {
namespace {

render::CameraPose behind() {
  render::CameraPose p;
  p.target = Eigen::Vector3d(10.0, 0.0, 5.0);
  p.eye = Eigen::Vector3d(0.0, 0.0, 5.0);  // 10 m astern, level
  p.up = Eigen::Vector3d(0.0, 0.0, -1.0);
  return p;
}

TEST(ViewCamera, NoAdjustmentIsTheRigsPose) {
  const auto p = adjusted_pose(behind(), ViewAdjustment{});
  EXPECT_TRUE(p.eye.isApprox(behind().eye));
  EXPECT_TRUE(p.target.isApprox(behind().target));
}

TEST(ViewCamera, OrbitTurnsAboutTheTargetAtTheSameDistance) {
  ViewAdjustment a;
  a.yaw = 0.5 * std::numbers::pi;
  const auto p = adjusted_pose(behind(), a);
  EXPECT_NEAR((p.eye - p.target).norm(), 10.0, 1e-9);
  EXPECT_NEAR(p.eye.z(), 5.0, 1e-9) << "a yaw stays level";
  EXPECT_NEAR(std::abs(p.eye.y()), 10.0, 1e-9) << "a quarter turn puts the eye abeam";
}

TEST(ViewCamera, TiltUpLooksFromAboveAndIsClamped) {
  ViewAdjustment a;
  a.orbit_by_pixels(0.0, 100.0);  // 0.5 rad
  const auto p = adjusted_pose(behind(), a);
  EXPECT_LT(p.eye.z(), 5.0) << "positive pitch raises the eye (smaller NED z)";
  EXPECT_NEAR(std::asin((5.0 - p.eye.z()) / 10.0), 0.5, 1e-9);
  a.orbit_by_pixels(0.0, 1e5);
  EXPECT_LT(a.pitch, 0.5 * std::numbers::pi);
}

TEST(ViewCamera, ZoomAndPan) {
  ViewAdjustment a;
  a.zoom_by_wheel(2.0);
  EXPECT_NEAR((adjusted_pose(behind(), a).eye - behind().target).norm(), 10.0 / 1.21, 1e-9);
  ViewAdjustment b;
  b.pan_by_pixels(behind(), 100.0, 0.0, 500.0);
  const auto p = adjusted_pose(behind(), b);
  EXPECT_NEAR((p.target - p.eye).norm(), 10.0, 1e-9);
  EXPECT_GT(std::abs(p.target.y()), 0.1) << "a sideways drag moves the view sideways";
  EXPECT_NEAR(p.target.z(), 5.0, 1e-9);
}

}  // namespace
}  // namespace divesim::gui
