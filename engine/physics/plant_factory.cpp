#include "physics/plant_factory.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "physics/bullet_plant.hpp"
#include "physics/rk4_plant.hpp"
#include "physics/thesis_tf_plant.hpp"

namespace divesim::physics {
namespace {

constexpr std::array<std::string_view, 3> kKinds = {"bullet", "rk4", "thesis_tf"};

[[noreturn]] void throw_unknown_kind(std::string_view kind) {
  std::string valid;
  for (const std::string_view k : kKinds) {
    if (!valid.empty()) valid += ", ";
    valid += k;
  }
  throw std::invalid_argument("unknown plant kind '" + std::string(kind) + "' (valid kinds: " + valid + ")");
}

}  // namespace

std::span<const std::string_view> plant_kinds() {
  return kKinds;
}

std::unique_ptr<Plant> make_plant(std::string_view kind, const model::VehicleParams& params,
                                  const PlantOptions& options) {
  if (kind == "bullet") return std::make_unique<BulletPlant>(params, options);
  if (kind == "rk4") return std::make_unique<Rk4Plant>(params);
  if (kind == "thesis_tf") return std::make_unique<ThesisTfPlant>();  // the thesis eq. 3.6 as printed
  throw_unknown_kind(kind);
}

std::unique_ptr<Plant> make_plant(std::string_view kind, std::shared_ptr<const model::VehicleModel> vehicle,
                                  const PlantOptions& options) {
  if (kind == "bullet") return std::make_unique<BulletPlant>(std::move(vehicle), options);
  if (kind == "rk4") return std::make_unique<Rk4Plant>(std::move(vehicle));
  if (kind == "thesis_tf") return std::make_unique<ThesisTfPlant>();
  throw_unknown_kind(kind);
}

}  // namespace divesim::physics
