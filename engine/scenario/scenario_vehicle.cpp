// [vehicle] section of a scenario.
#include <array>
#include <string_view>
#include <system_error>

#include "common/paths.hpp"
#include "scenario/scenario_sections.hpp"

namespace divesim::scenario::sections {
namespace {

constexpr std::string_view kDefaultVehicle = "vehicles/infante.toml";

// The first existing candidate: absolute as written, else beside the scenario, else under assets/.
std::optional<std::filesystem::path> resolve_vehicle(const std::string& written, const std::filesystem::path& scenario_dir,
                                                     std::string& tried) {
  const std::filesystem::path p(written);
  std::vector<std::filesystem::path> candidates;
  if (p.is_absolute()) {
    candidates.push_back(p);
  } else {
    candidates.push_back(scenario_dir / p);
    try {
      candidates.push_back(common::data_path("assets/" + written));
    } catch (const std::runtime_error&) {
      candidates.push_back(std::filesystem::path("assets") / p);  // only for the message
    }
  }
  for (const auto& c : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(c, ec)) return std::filesystem::weakly_canonical(c, ec);
    tried += (tried.empty() ? "" : ", ") + c.string();
  }
  return std::nullopt;
}

}  // namespace

VehicleConfig parse_vehicle(TableReader section, const std::filesystem::path& scenario_dir, common::Diagnostics& diag) {
  VehicleConfig v;
  const std::string written = section.string_or("file", kDefaultVehicle);
  v.overrides.linear_set = section.optional_choice("linear_set", model::kLinearSets);
  v.overrides.delta_weight = section.optional_number("delta_weight_N", Range::closed(-5000, 5000), "N");
  v.overrides.gravity = section.optional_number("gravity_m_s2", Range::closed(9.7, 9.9), "m/s^2");

  std::string tried;
  // A bare name ("remus100") is a shipped vehicle: vehicles/<name>.toml.
  const bool bare = !written.empty() && written.find_first_of("/\\.") == std::string::npos;
  const auto resolved = resolve_vehicle(bare ? "vehicles/" + written + ".toml" : written, scenario_dir, tried);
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
    if (v.buildup && v.overrides.linear_set) {
      section.error("linear_set", "only a model = \"coefficients\" vehicle has linear sets; " + v.file.filename().string() +
                                      " is model = \"" + v.model + "\"");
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
