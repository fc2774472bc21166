// Construction options shared by every plant kind. Vehicle data lives in model::VehicleParams; this
// holds only what the simulated world around the vehicle looks like.
#pragma once

#include "model/types.hpp"

namespace divesim::physics {

struct PlantOptions {
  // Seabed: a static plane at this NED depth [m]. Only the Bullet plant has contacts; the RK4
  // reference integrates free water and ignores the seabed.
  bool seabed = true;
  double seabed_depth = 200.0;
  double seabed_friction = 0.5;     // Coulomb coefficient, hull on sand or mud [-]
  double seabed_restitution = 0.0;  // a hull does not bounce off the bottom [-]
  // Collision hull: a box of these full extents along body x, y, z [m] (INFANTE is box-like:
  // 4.5 m long, 1.1 m wide, 0.6 m high). It is the contact geometry only; the mass and inertia
  // come from the vehicle parameters.
  model::Vec3 hull_extents = model::Vec3(4.5, 1.1, 0.6);
};

}  // namespace divesim::physics
