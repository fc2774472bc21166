// [uncertainty] section of a scenario: the plant differs from the vehicle the controllers are given
// (docs/scenario-format.md; docs/environment.md §8). Every run draws its perturbed plant from the
// scenario seed, so a Monte Carlo sweep that changes only the seed samples the uncertainty.
//
//   [uncertainty]
//   plant_linear_set = "A"            # plant from Set A, controllers keep the vehicle's Set B
//   [[uncertainty.perturbation]]
//   parameter = "hydro.M_uw"          # env::parameter_names()
//   percent = 50                      # relative: value * (1 + 50 % * d) ...
//   # amount = 22.4                   # ... or absolute: value + amount * d, in the parameter's SI unit
//   distribution = "uniform"          # d uniform on (-1, 1), or "normal" (truncated at clip_sigmas)
#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>
#include <string_view>

#include "common/number_format.hpp"
#include "common/suggest.hpp"
#include "scenario/scenario_disturbance_sections.hpp"
#include "scenario/vehicle_file.hpp"

namespace divesim::scenario::sections {
namespace {

constexpr std::array<std::string_view, 2> kDistributions = {"uniform", "normal"};

std::optional<world::Perturbation> parse_perturbation(TableReader t, const std::vector<std::string>& names) {
  world::Perturbation p;
  p.parameter = t.string("parameter");
  const auto percent = t.optional_number("percent", Range::closed(0, 1000), "%");
  const auto amount = t.optional_number("amount", Range::non_negative(), "");
  p.distribution = t.choice_or("distribution", kDistributions, "uniform") == "normal"
                       ? world::PerturbationDistribution::Normal
                       : world::PerturbationDistribution::Uniform;
  if (p.distribution == world::PerturbationDistribution::Normal)
    p.clip_sigmas = t.number_or("clip_sigmas", p.clip_sigmas, Range::open_closed(0, 10), "");
  if (percent.has_value() == amount.has_value()) {
    t.table_error("table '" + t.path() +
                  "': expected exactly one of percent (relative) and amount (absolute)");
    return std::nullopt;
  }
  p.mode = percent ? world::PerturbationMode::Relative : world::PerturbationMode::Absolute;
  p.amount = percent ? *percent : *amount;
  if (t.has("parameter") && std::find(names.begin(), names.end(), p.parameter) == names.end()) {
    const std::string message =
        "unknown parameter '" + p.parameter + "'" + common::did_you_mean(p.parameter, names);
    t.error("parameter", message + " (docs/environment.md §8 lists them)");
    return std::nullopt;
  }
  return p;
}

}  // namespace

UncertaintyConfig parse_uncertainty(TableReader section, const VehicleConfig& vehicle,
                                    common::Diagnostics& diag) {
  UncertaintyConfig u;
  u.plant_nominal = vehicle.params;
  if (!section.present()) return u;
  u.present = true;
  const bool buildup = vehicle.buildup.has_value();
  if (buildup) {
    // A build-up vehicle's perturbations name its own parameters (world::buildup_parameter_names()).
    if (section.has("plant_linear_set")) {
      section.error("plant_linear_set", "only a model = \"coefficients\" vehicle has linear sets; " +
                                            vehicle.file.filename().string() + " is model = \"" +
                                            vehicle.model + "\"");
    }
  } else {
    u.plant_linear_set = section.optional_choice("plant_linear_set", model::kLinearSets);
  }
  if (u.plant_linear_set && !vehicle.file.empty()) {
    VehicleOverrides overrides = vehicle.overrides;
    overrides.linear_set = u.plant_linear_set;
    try {
      u.plant_nominal = load_vehicle(vehicle.file, overrides);
    } catch (const common::InputError& e) {
      diag.append(e);
    }
  }
  const std::vector<std::string> names =
      buildup ? world::buildup_parameter_names() : world::parameter_names();
  std::set<std::string> seen;
  for (TableReader t : section.array_of_tables("perturbation")) {
    const auto p = parse_perturbation(t, names);
    if (!p) continue;
    // Each added-mass cross pair is one parameter (docs/model.md §1.3): naming both is a duplicate.
    if (!seen.insert(world::perturbation_key(p->parameter)).second) {
      t.error("parameter", world::perturbed_twice_message(p->parameter));
      continue;
    }
    try {  // what only the nominal value can tell: a relative perturbation of a zero does nothing
      if (buildup) {
        world::validate(world::UncertaintySpec{{*p}}, *vehicle.buildup);
      } else {
        world::validate(world::UncertaintySpec{{*p}}, u.plant_nominal);
      }
      u.spec.perturbations.push_back(*p);
    } catch (const std::invalid_argument& e) {
      t.error(p->mode == world::PerturbationMode::Relative ? "percent" : "amount", e.what());
    }
  }
  return u;
}

void write_uncertainty(const UncertaintyConfig& u, TomlWriter& out) {
  if (!u.present) return;
  out.table("uncertainty");
  if (u.plant_linear_set) out.string("plant_linear_set", *u.plant_linear_set);
  for (const world::Perturbation& p : u.spec.perturbations) {
    out.array_table("uncertainty.perturbation");
    out.string("parameter", p.parameter);
    out.number(p.mode == world::PerturbationMode::Relative ? "percent" : "amount", p.amount);
    const bool normal = p.distribution == world::PerturbationDistribution::Normal;
    out.string("distribution", normal ? "normal" : "uniform");
    if (normal) out.number("clip_sigmas", p.clip_sigmas);
  }
}

}  // namespace divesim::scenario::sections
