#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace divesim::render {
namespace {

const Eigen::Vector3d kUp(0.0, 0.0, -1.0);  // NED: up is -z

}  // namespace

std::optional<CameraMode> parse_camera_mode(std::string_view name) {
  if (name == "chase") return CameraMode::chase;
  if (name == "side") return CameraMode::side;
  if (name == "orbit") return CameraMode::orbit;
  if (name == "fixed") return CameraMode::fixed;
  return std::nullopt;
}

std::string to_string(CameraMode mode) {
  switch (mode) {
    case CameraMode::chase:
      return "chase";
    case CameraMode::side:
      return "side";
    case CameraMode::orbit:
      return "orbit";
    case CameraMode::fixed:
      return "fixed";
  }
  return "chase";
}

CameraPose camera_pose(const CameraSettings& s, const telemetry::Sample& vehicle) {
  const Eigen::Vector3d p(vehicle.x, vehicle.y, vehicle.z);
  CameraPose pose{p, p, kUp, 0.7};
  switch (s.mode) {
    case CameraMode::chase: {
      // Heading only: following pitch and roll as well makes a dive look level and hides what it shows.
      // The camera sits off to port by chase_offset so the vehicle's profile (and its pitch) shows.
      const Eigen::Vector3d heading(std::cos(vehicle.yaw), std::sin(vehicle.yaw), 0.0);
      const Eigen::Vector3d back(std::cos(vehicle.yaw - s.chase_offset_rad),
                                 std::sin(vehicle.yaw - s.chase_offset_rad), 0.0);
      pose.eye = p - s.chase_distance_m * back + s.chase_height_m * kUp;
      pose.target = p + 1.5 * heading;
      break;
    }
    case CameraMode::side:
      // From starboard looking to port (along -y): north (x) runs to the right and depth downward.
      pose.eye = p + Eigen::Vector3d(0.0, s.side_distance_m, 0.0);
      pose.target = p;
      break;
    case CameraMode::orbit: {
      const double azimuth = 2.0 * std::numbers::pi * vehicle.t / s.orbit_period_s;
      pose.eye = p + Eigen::Vector3d(s.orbit_radius_m * std::cos(azimuth),
                                     s.orbit_radius_m * std::sin(azimuth), -0.3 * s.orbit_radius_m);
      pose.target = p;
      break;
    }
    case CameraMode::fixed: {
      // Zoom like a camera operator: keep the vehicle about tripod_frame_m across whatever the distance.
      const double distance = std::max((p - s.tripod).norm(), 1.0);
      pose.fov_y = std::clamp(2.0 * std::atan(0.5 * s.tripod_frame_m / distance), 0.08, 0.9);
      pose.eye = s.tripod;
      pose.target = p;
      break;
    }
  }
  // Cameras stay under water: the scene is drawn for an underwater eye (fog, the surface from below).
  pose.eye.z() = std::max(pose.eye.z(), 0.6);
  return pose;
}

CameraPose camera_pose(const CameraSettings& settings, const telemetry::Sample& lead,
                       std::span<const Eigen::Vector3d> positions) {
  if (positions.empty()) return camera_pose(settings, lead);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : positions) centre += p;
  centre /= static_cast<double>(positions.size());
  double radius = 0.0;
  for (const auto& p : positions) radius = std::max(radius, (p - centre).norm());
  // One vehicle (4.5 m long) fills the single-vehicle rigs' view comfortably; the group's extent
  // grows the distances from there.
  const double scale = std::max(1.0, (2.0 * radius + 4.5) / 6.0);
  CameraSettings scaled = settings;
  scaled.chase_distance_m *= scale;
  scaled.chase_height_m *= scale;
  scaled.side_distance_m *= scale;
  scaled.orbit_radius_m *= scale;
  scaled.tripod_frame_m *= scale;
  telemetry::Sample group = lead;
  group.x = centre.x();
  group.y = centre.y();
  group.z = centre.z();
  return camera_pose(scaled, group);
}

Eigen::Vector3d tripod_for(const telemetry::Sample& start) {
  const Eigen::Vector3d heading(std::cos(start.yaw), std::sin(start.yaw), 0.0);
  const Eigen::Vector3d starboard(-heading.y(), heading.x(), 0.0);
  Eigen::Vector3d tripod = Eigen::Vector3d(start.x, start.y, start.z) + 10.0 * heading + 14.0 * starboard;
  tripod.z() = std::max(start.z - 3.0, 0.6);
  return tripod;
}

}  // namespace divesim::render
