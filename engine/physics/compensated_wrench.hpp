// The compensated wrench of design.md §4: the world-frame force and torque that make a plain rigid
// body (scalar mass, diagonal inertia, integrated by Bullet) follow a prescribed body-frame
// acceleration nu_dot, here the full Fossen model with added mass. Pure maths, no Bullet types, so
// the derivation is unit-tested on its own.
#pragma once

#include "model/types.hpp"

namespace divesim::physics {

struct WorldWrench {
  model::Vec3 force = model::Vec3::Zero();   // world frame [N], applied at the body origin
  model::Vec3 torque = model::Vec3::Zero();  // world frame [N m]
};

// body_to_world: rotation R of the body (body -> world); nu: body velocity [u v w p q r];
// nu_dot: wanted body-frame acceleration; mass, inertia: what the integrating rigid body was given
// (principal moments about its origin, body axes).
WorldWrench compensated_wrench(const model::Mat3& body_to_world, const model::Vec6& nu,
                               const model::Vec6& nu_dot, double mass, const model::Vec3& inertia);

}  // namespace divesim::physics
