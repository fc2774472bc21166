// Reads a vehicle file (assets/vehicles/*.toml) into model::VehicleParams. Keys map 1:1 onto the
// fields of VehicleParams, grouped in tables as in infante.toml. Every coefficient is required (a
// silent zero would be a wrong vehicle); physically meaningless values are refused with the reason.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "model/vehicle_params.hpp"

namespace divesim::scenario {

// Values a scenario may change without editing the vehicle file. Applied before the physical
// checks, so a scenario cannot produce a vehicle the file itself would have been refused for.
struct VehicleOverrides {
  std::optional<std::string> linear_set;  // "A" or "B" (docs/model.md §1.4)
  std::optional<double> delta_weight;     // W - B [N]
  std::optional<double> gravity;          // g [m/s^2]
};

// Throws InputError (file:line:column, key, expectation) for syntax errors, unknown, missing or
// out-of-range keys and physically meaningless combinations.
model::VehicleParams load_vehicle(const std::filesystem::path& path, const VehicleOverrides& overrides = {});

}  // namespace divesim::scenario
