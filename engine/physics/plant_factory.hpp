// Builds a plant by name (scenario files and the command line choose it): "bullet" (the default,
// Bullet hull with the force module and seabed contact) or "rk4" (the RK4 reference in free water).
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "model/vehicle_model.hpp"
#include "model/vehicle_params.hpp"
#include "physics/plant.hpp"
#include "physics/plant_options.hpp"

namespace divesim::physics {

inline constexpr std::string_view kDefaultPlantKind = "bullet";

// The valid kinds, default first.
std::span<const std::string_view> plant_kinds();

// Throws std::invalid_argument naming the valid kinds when kind is not one of them.
std::unique_ptr<Plant> make_plant(std::string_view kind, const model::VehicleParams& params,
                                  const PlantOptions& options = {});
// The same for any vehicle model ("thesis_tf" ignores it: its plant is the printed INFANTE transfer
// function).
std::unique_ptr<Plant> make_plant(std::string_view kind, std::shared_ptr<const model::VehicleModel> vehicle,
                                  const PlantOptions& options = {});

}  // namespace divesim::physics
