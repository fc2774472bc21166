// Camera and model matrices for GL, built in the NED world frame directly (x north, y east, z down):
// look_at only needs an "up" vector, so the world never has to be converted to GL's y-up convention.
#pragma once

#include <Eigen/Core>

namespace divesim::render {

// Right-handed view matrix: camera at eye looking at target, with up projected to the screen's vertical.
Eigen::Matrix4f look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);
// OpenGL clip-space perspective projection; fov_y in radians.
Eigen::Matrix4f perspective(double fov_y, double aspect, double near_m, double far_m);
// Body-to-NED rotation for zyx Euler angles (Fossen's R(Theta)): x forward, y starboard, z down.
Eigen::Matrix3d body_to_ned(double roll, double pitch, double yaw);

}  // namespace divesim::render
