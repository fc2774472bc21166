// INFANTE's mass properties with no water at all (no added mass, no hydrodynamic forces, W = B, CB at
// the CG): a free rigid body, for the torque-free tests.
#pragma once

#include <string>

#include "model/vehicle_params.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing {

inline model::VehicleParams rigid_body_only() {
  model::VehicleParams p = divesim::testing::infante();
  // Move-assigned: GCC 12 at -O3 flags assigning a literal to a std::string member with a bogus
  // -Wrestrict (GCC bug 105329).
  p.name = std::string("INFANTE rigid body in vacuum");
  p.hydro = model::HydroCoefficients{};
  p.r_B = p.r_G;
  p.delta_weight = 0.0;
  return p;
}

}  // namespace divesim::physics::testing
