// The shipped INFANTE vehicle for tests, loaded through the same loader as the executable so the tests
// check the file users run, not a retyped copy.
#pragma once

#include "common/paths.hpp"
#include "model/vehicle_params.hpp"
#include "scenario/vehicle_file.hpp"

namespace divesim::testing {

inline model::VehicleParams infante() {
  return scenario::load_vehicle(common::data_path("assets/vehicles/infante.toml"));
}

// The table's buoyancy B = 21898 N, neutral: g = 9.80 makes W = m g = B (model.md §1.3), which is the
// hydrostatics every number of model.md §1.5 is computed with.
inline model::VehicleParams infante_table_buoyancy() {
  model::VehicleParams p = infante();
  p.gravity = 9.80;
  p.delta_weight = 0.0;
  return p;
}

}  // namespace divesim::testing
