// [vehicle] section of a scenario.
#include <array>
#include <string_view>

#include "common/paths.hpp"
#include "scenario/scenario_sections.hpp"

namespace divesim::scenario::sections {
namespace {

constexpr std::string_view kDefaultVehicle = "vehicles/infante.toml";

}  // namespace

VehicleConfig parse_vehicle(TableReader section, const std::filesystem::path& scenario_dir,
                            common::Diagnostics& diag) {
  VehicleConfig v;
  const std::string written = section.string_or("file", kDefaultVehicle);
  v.overrides.linear_set = section.optional_choice("linear_set", model::kLinearSets);
  v.overrides.delta_weight = section.optional_number("delta_weight_N", Range::closed(-5000, 5000), "N");
  v.overrides.gravity = section.optional_number("gravity_m_s2", Range::closed(9.7, 9.9), "m/s^2");

  std::string tried;
  // A bare name ("remus100") is a shipped vehicle: vehicles/<name>.toml.
  const bool bare = !written.empty() && written.find_first_of("/\\.") == std::string::npos;
  const auto resolved =
      common::find_named_file(bare ? "vehicles/" + written + ".toml" : written, scenario_dir, tried);
  if (!resolved) {
    section.error("file", "vehicle file \"" + written + "\" not found; looked in: " + tried);
    return v;
  }
  v.file = *resolved;
  try {
    VehicleDescription d = load_vehicle_file(v.file, v.overrides);
    v.params = std::move(d.params);
    v.model = d.model;
    v.buildup = std::move(d.buildup);
    v.shape = d.shape;
    if (v.buildup && v.overrides.linear_set) {
      section.error("linear_set", "only a model = \"coefficients\" vehicle has linear sets; " +
                                      v.file.filename().string() + " is model = \"" + v.model + "\"");
    }
  } catch (const common::InputError& e) {
    diag.append(e);
  }
  return v;
}

void write_vehicle(const VehicleConfig& vehicle, TomlWriter& out) {
  out.table("vehicle");
  out.string("file", vehicle.file.string());
  if (vehicle.overrides.linear_set) out.string("linear_set", *vehicle.overrides.linear_set);
  if (vehicle.overrides.delta_weight) out.number("delta_weight_N", *vehicle.overrides.delta_weight);
  if (vehicle.overrides.gravity) out.number("gravity_m_s2", *vehicle.overrides.gravity);
}

}  // namespace divesim::scenario::sections
