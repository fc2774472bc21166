// The 3D view's camera: one of the renderer's rigs (chase, side, orbit, fixed; render/camera.hpp) with
// the user's mouse orbit, pan and zoom applied on top, so the rig keeps following the vehicle while the
// user looks around it.
#pragma once

#include "render/camera.hpp"

namespace divesim::gui {

struct ViewAdjustment {
  double yaw = 0.0;                               // turn about the target, around the NED down axis [rad]
  double pitch = 0.0;                             // tilt above (+) or below the rig's line of sight [rad]
  double zoom = 1.0;                              // > 1: closer
  Eigen::Vector3d pan = Eigen::Vector3d::Zero();  // shift of eye and target [m, NED]

  // A mouse drag of (dx, dy) pixels: left button orbits, right (or middle) button pans.
  void orbit_by_pixels(double dx, double dy);
  void pan_by_pixels(const render::CameraPose& pose, double dx, double dy, double view_height_px);
  void zoom_by_wheel(double clicks);
  void clear() { *this = ViewAdjustment{}; }
};

render::CameraPose adjusted_pose(const render::CameraPose& rig, const ViewAdjustment& adjustment);

}  // namespace divesim::gui
