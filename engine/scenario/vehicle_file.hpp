// Reads a vehicle file (assets/vehicles/*.toml, docs/vehicle-format.md). [vehicle] model says which
// model family describes the vehicle:
//   "coefficients" (the default when absent; infante.toml): a table of hydrodynamic derivatives, keys
//     1:1 onto model::VehicleParams, for model::Hydrodynamics;
//   "component_buildup" (remus100.toml): a torpedo-shaped AUV by its geometry, propeller and fins, keys
//     onto model::ComponentBuildupParams, for model::ComponentBuildup.
// Every value is required unless documented with a default (a silent zero would be a wrong vehicle);
// physically meaningless values are refused with the reason.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "model/component_buildup_params.hpp"
#include "model/hull_shape.hpp"
#include "model/vehicle_params.hpp"

namespace divesim::scenario {

// Values a scenario may change without editing the vehicle file. Applied before the physical
// checks, so a scenario cannot produce a vehicle the file itself would have been refused for.
struct VehicleOverrides {
  std::optional<std::string> linear_set;  // "A" or "B" (docs/model.md §1.4)
  std::optional<double> delta_weight;     // W - B [N]
  std::optional<double> gravity;          // g [m/s^2]
  bool operator==(const VehicleOverrides&) const = default;
};

// Throws InputError (file:line:column, key, expectation) for syntax errors, unknown, missing or
// out-of-range keys and physically meaningless combinations.
// A coefficient-family file only: a component_buildup file is refused with a message naming [vehicle] model.
model::VehicleParams load_vehicle(const std::filesystem::path& path, const VehicleOverrides& overrides = {});

inline constexpr std::string_view kCoefficientsFamily = "coefficients";
inline constexpr std::string_view kComponentBuildupFamily = "component_buildup";
inline constexpr std::array<std::string_view, 2> kModelFamilies = {kCoefficientsFamily,
                                                                   kComponentBuildupFamily};

// A vehicle file of either family.
struct VehicleDescription {
  std::string model = std::string(kCoefficientsFamily);  // one of kModelFamilies
  // coefficients: the file. component_buildup: a stand-in holding only what the family shares with the
  // coefficient table (name, length, density, mass, inertia, r_G, r_B, g, W - B, fin stall angle =
  // the fins' saturation, and the added mass X_udot, Y_vdot, Z_wdot the strip wave model takes); the
  // other hydrodynamic derivatives are zero and must not be used.
  model::VehicleParams params;
  std::optional<model::ComponentBuildupParams> buildup;  // component_buildup only
  // component_buildup only: how the renderer draws it ([shape]; defaults when absent). A coefficient
  // vehicle is drawn as INFANTE (render/hull_mesh.hpp).
  std::optional<model::HullShape> shape;
  bool has_propeller() const { return buildup.has_value(); }
  bool operator==(const VehicleDescription&) const = default;
};

// Either family. The overrides apply to both (linear_set only to coefficients: refused otherwise).
VehicleDescription load_vehicle_file(const std::filesystem::path& path,
                                     const VehicleOverrides& overrides = {});

// The description in the keys and units of its family (scenario/vehicle_file_writer.cpp): every
// value written out, the heave/pitch linear set in use only, gravity as gravity_m_s2. Written to a
// file, load_vehicle_file gives back a description equal to this one (tests/unit/sim/test_vehicle_file.cpp).
std::string vehicle_to_toml(const VehicleDescription& vehicle);

}  // namespace divesim::scenario
