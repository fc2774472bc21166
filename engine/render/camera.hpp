// The four camera rigs of the dive video. All are pure functions of the state being drawn (and, for the
// orbit, of time), so the same telemetry always gives the same frames.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "telemetry/telemetry.hpp"

namespace divesim::render {

enum class CameraMode {
  chase,  // behind, above and a little to port of the vehicle, following its heading
  side,   // from starboard, level: depth is vertical and x runs left to right, as in the thesis' x-z plots
  orbit,  // circles the vehicle once per orbit period
  fixed,  // a tripod beside the start of the run that turns and zooms to follow the vehicle
};

std::optional<CameraMode> parse_camera_mode(std::string_view name);
std::string to_string(CameraMode mode);

struct CameraPose {
  Eigen::Vector3d eye;     // NED [m]
  Eigen::Vector3d target;  // NED [m]
  Eigen::Vector3d up;      // NED direction shown upward on screen
  double fov_y = 0.7;      // [rad]
};

struct CameraSettings {
  CameraMode mode = CameraMode::chase;
  double chase_distance_m = 10.0;
  double chase_height_m = 2.6;
  double chase_offset_rad = 0.5;  // how far round to port from dead astern
  double side_distance_m = 9.0;
  double orbit_radius_m = 11.0;
  double orbit_period_s = 60.0;  // sim seconds per turn
  // Where the fixed camera stands (NED); tripod_for() puts it beside a run's first position.
  Eigen::Vector3d tripod = Eigen::Vector3d(-10.0, 14.0, 3.0);
  double tripod_frame_m = 9.0;  // the fixed camera zooms so about this much is in view at the vehicle
};

// A tripod 10 m ahead of and 14 m to starboard of the start, 3 m above it (kept below the surface).
Eigen::Vector3d tripod_for(const telemetry::Sample& start);

CameraPose camera_pose(const CameraSettings& settings, const telemetry::Sample& vehicle);

// The same rig framing several vehicles (a comparison, render/fleet.hpp): aimed at their mean position
// with its distances (and the fixed camera's frame) grown with how far apart they are, so all stay in
// view; it follows the heading and time of `lead` (the first vehicle's state).
CameraPose camera_pose(const CameraSettings& settings, const telemetry::Sample& lead,
                       std::span<const Eigen::Vector3d> positions);

}  // namespace divesim::render
