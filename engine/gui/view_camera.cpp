#include "gui/view_camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace divesim::gui {
namespace {

constexpr double kRadiansPerPixel = 0.005;
constexpr double kZoomPerClick = 1.1;
constexpr double kMaxPitch = 1.45;  // short of straight up or down, where "up" would flip [rad]

}  // namespace

void ViewAdjustment::orbit_by_pixels(double dx, double dy) {
  yaw += dx * kRadiansPerPixel;
  pitch = std::clamp(pitch + dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void ViewAdjustment::pan_by_pixels(const render::CameraPose& pose, double dx, double dy,
                                   double view_height_px) {
  // Move by what the pixels span at the target's distance, so the point under the mouse follows it.
  const Eigen::Vector3d forward = (pose.target - pose.eye).normalized();
  const Eigen::Vector3d right = forward.cross(pose.up).normalized();
  const Eigen::Vector3d screen_up = right.cross(forward).normalized();
  const double distance = (pose.target - pose.eye).norm();
  const double metres_per_px = 2.0 * distance * std::tan(0.5 * pose.fov_y) / std::max(1.0, view_height_px);
  pan += (-dx * right + dy * screen_up) * metres_per_px;
}

void ViewAdjustment::zoom_by_wheel(double clicks) {
  zoom = std::clamp(zoom * std::pow(kZoomPerClick, clicks), 0.05, 20.0);
}

render::CameraPose adjusted_pose(const render::CameraPose& rig, const ViewAdjustment& a) {
  render::CameraPose pose = rig;
  Eigen::Vector3d offset = rig.eye - rig.target;
  // Yaw about NED down (z), then tilt about the horizontal axis across the line of sight.
  offset = Eigen::AngleAxisd(a.yaw, Eigen::Vector3d::UnitZ()) * offset;
  Eigen::Vector3d across = offset.cross(Eigen::Vector3d::UnitZ());
  if (across.norm() > 1e-9) {
    const double elevation = std::atan2(-offset.z(), std::hypot(offset.x(), offset.y()));
    const double tilt = std::clamp(elevation + a.pitch, -kMaxPitch, kMaxPitch) - elevation;
    offset = Eigen::AngleAxisd(-tilt, across.normalized()) * offset;  // about offset x down: + lowers
  }
  offset /= a.zoom;
  pose.target = rig.target + a.pan;
  pose.eye = pose.target + offset;
  return pose;
}

}  // namespace divesim::gui
