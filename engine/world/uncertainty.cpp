#include "world/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "common/suggest.hpp"

namespace divesim::world {

namespace {
using model::HydroCoefficients;
using model::VehicleParams;

template <typename Params>
struct EntryOf {
  std::string_view name;
  std::function<double&(Params&)> ref;
  bool must_be_positive = false;
};
using Entry = EntryOf<VehicleParams>;
using model::ComponentBuildupParams;
using BuildupEntry = EntryOf<ComponentBuildupParams>;

#define DIVESIM_HYDRO(field)                                                          \
  Entry {                                                                             \
    "hydro." #field, [](VehicleParams& v) -> double& { return v.hydro.field; }, false \
  }

const std::vector<Entry>& table() {
  static const std::vector<Entry> t = {
      {"mass", [](VehicleParams& v) -> double& { return v.mass; }, true},
      {"inertia.x", [](VehicleParams& v) -> double& { return v.inertia.x(); }, true},
      {"inertia.y", [](VehicleParams& v) -> double& { return v.inertia.y(); }, true},
      {"inertia.z", [](VehicleParams& v) -> double& { return v.inertia.z(); }, true},
      {"r_G.x", [](VehicleParams& v) -> double& { return v.r_G.x(); }, false},
      {"r_G.y", [](VehicleParams& v) -> double& { return v.r_G.y(); }, false},
      {"r_G.z", [](VehicleParams& v) -> double& { return v.r_G.z(); }, false},
      {"r_B.x", [](VehicleParams& v) -> double& { return v.r_B.x(); }, false},
      {"r_B.y", [](VehicleParams& v) -> double& { return v.r_B.y(); }, false},
      {"r_B.z", [](VehicleParams& v) -> double& { return v.r_B.z(); }, false},
      {"delta_weight", [](VehicleParams& v) -> double& { return v.delta_weight; }, false},
      {"length", [](VehicleParams& v) -> double& { return v.length; }, true},
      {"water_density", [](VehicleParams& v) -> double& { return v.water_density; }, true},
      {"fins.stall_angle", [](VehicleParams& v) -> double& { return v.fins.stall_angle; }, true},
      DIVESIM_HYDRO(X_udot),
      DIVESIM_HYDRO(Y_vdot),
      DIVESIM_HYDRO(Y_rdot),
      DIVESIM_HYDRO(Z_wdot),
      DIVESIM_HYDRO(Z_qdot),
      DIVESIM_HYDRO(K_pdot),
      DIVESIM_HYDRO(M_wdot),
      DIVESIM_HYDRO(M_qdot),
      DIVESIM_HYDRO(N_vdot),
      DIVESIM_HYDRO(N_rdot),
      DIVESIM_HYDRO(X_uu),
      DIVESIM_HYDRO(X_ww),
      DIVESIM_HYDRO(X_vv),
      DIVESIM_HYDRO(X_qq),
      DIVESIM_HYDRO(X_rr),
      DIVESIM_HYDRO(X_wq),
      DIVESIM_HYDRO(Y_uv),
      DIVESIM_HYDRO(Y_ur),
      DIVESIM_HYDRO(Y_vv),
      DIVESIM_HYDRO(Y_rr),
      DIVESIM_HYDRO(N_uv),
      DIVESIM_HYDRO(N_ur),
      DIVESIM_HYDRO(N_vv),
      DIVESIM_HYDRO(N_rr),
      DIVESIM_HYDRO(Z_uw),
      DIVESIM_HYDRO(Z_uq),
      DIVESIM_HYDRO(Z_ww),
      DIVESIM_HYDRO(M_uw),
      DIVESIM_HYDRO(M_uq),
      DIVESIM_HYDRO(M_qq),
      DIVESIM_HYDRO(K_p),
      DIVESIM_HYDRO(K_pp),
      DIVESIM_HYDRO(Z_ds),
      DIVESIM_HYDRO(M_ds),
      DIVESIM_HYDRO(Y_dr),
      DIVESIM_HYDRO(N_dr),
      DIVESIM_HYDRO(X_dsds),
      DIVESIM_HYDRO(X_drdr),
      DIVESIM_HYDRO(X_wds),
      DIVESIM_HYDRO(X_qds),
  };
  return t;
}
#undef DIVESIM_HYDRO

// The added-mass cross pairs: one parameter each, under two names (docs/model.md §1.3).
struct LinkedPair {
  std::string_view first, second;
};
constexpr LinkedPair kLinkedPairs[] = {{"hydro.Y_rdot", "hydro.N_vdot"}, {"hydro.Z_qdot", "hydro.M_wdot"}};

#define DIVESIM_BUILDUP(name, field, positive)                                   \
  BuildupEntry {                                                                 \
    name, [](ComponentBuildupParams& v) -> double& { return v.field; }, positive \
  }

// The build-up family's parameters, named after the vehicle file's keys (docs/vehicle-format.md).
const std::vector<BuildupEntry>& buildup_table() {
  static const std::vector<BuildupEntry> t = {
      DIVESIM_BUILDUP("hull.length", length, true),
      DIVESIM_BUILDUP("hull.diameter", diameter, true),
      DIVESIM_BUILDUP("hull.spheroid_scale", spheroid_scale, true),
      DIVESIM_BUILDUP("hull.planform_fraction", planform_fraction, true),
      DIVESIM_BUILDUP("hull.drag_coefficient", hull_drag_coefficient, false),
      DIVESIM_BUILDUP("hull.oswald_efficiency", oswald_efficiency, true),
      DIVESIM_BUILDUP("r_G.x", r_G.x(), false),
      DIVESIM_BUILDUP("r_G.y", r_G.y(), false),
      DIVESIM_BUILDUP("r_G.z", r_G.z(), false),
      DIVESIM_BUILDUP("r_B.x", r_B.x(), false),
      DIVESIM_BUILDUP("r_B.y", r_B.y(), false),
      DIVESIM_BUILDUP("r_B.z", r_B.z(), false),
      DIVESIM_BUILDUP("delta_weight", delta_weight, false),
      DIVESIM_BUILDUP("water_density", rho, true),
      DIVESIM_BUILDUP("added_mass.roll_inertia_ratio", roll_added_inertia_ratio, false),
      DIVESIM_BUILDUP("damping.surge_time_constant", surge_time_constant, true),
      DIVESIM_BUILDUP("damping.sway_time_constant", sway_time_constant, true),
      DIVESIM_BUILDUP("damping.yaw_time_constant", yaw_time_constant, true),
      DIVESIM_BUILDUP("damping.roll_damping_ratio", roll_damping_ratio, false),
      DIVESIM_BUILDUP("damping.pitch_damping_ratio", pitch_damping_ratio, false),
      DIVESIM_BUILDUP("damping.surge_fade_rate", surge_fade_rate, false),
      DIVESIM_BUILDUP("propeller.thrust_deduction", propeller.thrust_deduction, false),
      DIVESIM_BUILDUP("propeller.advance_speed_ratio", propeller.advance_speed_ratio, true),
      DIVESIM_BUILDUP("propeller.kt0", propeller.kt0, false),
      DIVESIM_BUILDUP("propeller.kq0", propeller.kq0, false),
      DIVESIM_BUILDUP("propeller.kt_max", propeller.kt_max, false),
      DIVESIM_BUILDUP("propeller.kq_max", propeller.kq_max, false),
      DIVESIM_BUILDUP("rudder.area", rudder.area, true),
      DIVESIM_BUILDUP("rudder.lift_slope", rudder.lift_slope, true),
      DIVESIM_BUILDUP("rudder.x", rudder.x, false),
      DIVESIM_BUILDUP("stern.area", stern.area, true),
      DIVESIM_BUILDUP("stern.lift_slope", stern.lift_slope, true),
      DIVESIM_BUILDUP("stern.x", stern.x, false),
  };
  return t;
}
#undef DIVESIM_BUILDUP

const std::vector<Entry>& entries(const VehicleParams*) {
  return table();
}
const std::vector<BuildupEntry>& entries(const ComponentBuildupParams*) {
  return buildup_table();
}

template <typename Params>
std::vector<std::string> names_of() {
  std::vector<std::string> out;
  for (const auto& e : entries(static_cast<const Params*>(nullptr))) out.emplace_back(e.name);
  return out;
}

template <typename Params>
const EntryOf<Params>& find_entry(std::string_view name) {
  for (const auto& e : entries(static_cast<const Params*>(nullptr)))
    if (e.name == name) return e;
  const std::vector<std::string> names = names_of<Params>();
  throw std::invalid_argument("uncertainty: unknown parameter '" + std::string(name) + "'" +
                              common::did_you_mean(name, names));
}

double draw(const Perturbation& p, Rng& rng) {
  if (p.distribution == PerturbationDistribution::Uniform) return uniform_symmetric(rng);
  // Truncation by redrawing: the chance of 64 consecutive rejections at clip_sigmas >= 0.1 is
  // below 1e-100, so the loop bound is never the answer; it only keeps the loop finite.
  for (int i = 0; i < 64; ++i) {
    const double d = standard_normal(rng);
    if (std::abs(d) <= p.clip_sigmas) return d;
  }
  return 0.0;
}
// The checks and the draws, the same for both families (the header). Each added-mass cross pair is
// one parameter of the coefficient table; the build-up family has no such pair.
template <typename Params>
void validate_for(const UncertaintySpec& spec, const Params& nominal) {
  std::set<std::string> seen;
  for (const Perturbation& p : spec.perturbations) {
    const auto& e = find_entry<Params>(p.parameter);
    if (!seen.insert(perturbation_key(p.parameter)).second)
      throw std::invalid_argument("uncertainty: " + perturbed_twice_message(p.parameter));
    if (!(p.amount >= 0.0) || !std::isfinite(p.amount))
      throw std::invalid_argument("uncertainty: \"" + p.parameter + "\": amount must be finite and >= 0");
    if (p.distribution == PerturbationDistribution::Normal &&
        !(p.clip_sigmas >= 0.1 && p.clip_sigmas <= 10.0))
      throw std::invalid_argument("uncertainty: \"" + p.parameter + "\": clip_sigmas must be in [0.1, 10]");
    Params copy = nominal;
    if (p.mode == PerturbationMode::Relative && e.ref(copy) == 0.0)
      throw std::invalid_argument("uncertainty: \"" + p.parameter +
                                  "\" is 0 in the nominal vehicle, so a relative perturbation does nothing; "
                                  "use an absolute one");
  }
}

template <typename Params>
Params perturb_for(const Params& nominal, const UncertaintySpec& spec, Rng& rng,
                   std::vector<AppliedPerturbation>* applied) {
  validate_for(spec, nominal);
  Params out = nominal;
  for (const Perturbation& p : spec.perturbations) {
    const auto& e = find_entry<Params>(p.parameter);
    double& value = e.ref(out);
    const double nominal_value = value;
    const double d = draw(p, rng);
    value = (p.mode == PerturbationMode::Relative) ? nominal_value * (1.0 + p.amount / 100.0 * d)
                                                   : nominal_value + p.amount * d;
    if (e.must_be_positive && !(value > 0.0))
      throw std::invalid_argument("uncertainty: \"" + p.parameter + "\" drawn as " + std::to_string(value) +
                                  " (must stay > 0); the perturbation is too wide");
    if constexpr (std::is_same_v<Params, VehicleParams>) {
      const std::string_view other = linked_parameter(p.parameter);
      if (!other.empty()) find_entry<Params>(other).ref(out) = value;
    }
    if (applied) applied->push_back({p.parameter, nominal_value, value});
  }
  return out;
}

}  // namespace

std::string_view linked_parameter(std::string_view parameter) {
  for (const LinkedPair& pair : kLinkedPairs) {
    if (parameter == pair.first) return pair.second;
    if (parameter == pair.second) return pair.first;
  }
  return {};
}

std::string perturbation_key(std::string_view parameter) {
  const std::string_view partner = linked_parameter(parameter);
  return std::string(partner.empty() ? parameter : std::min(parameter, partner));
}

std::string perturbed_twice_message(std::string_view parameter) {
  const std::string_view partner = linked_parameter(parameter);
  std::string message(1, '"');
  message.append(parameter).append("\" is perturbed twice");
  if (!partner.empty())
    message.append(" (").append(parameter).append(" and ").append(partner).append(" are one parameter)");
  return message;
}

std::vector<std::string> parameter_names() {
  return names_of<VehicleParams>();
}

std::vector<std::string> buildup_parameter_names() {
  return names_of<ComponentBuildupParams>();
}

void validate(const UncertaintySpec& spec, const model::VehicleParams& nominal) {
  validate_for(spec, nominal);
}

void validate(const UncertaintySpec& spec, const model::ComponentBuildupParams& nominal) {
  validate_for(spec, nominal);
}

model::VehicleParams perturb(const model::VehicleParams& nominal, const UncertaintySpec& spec, Rng& rng,
                             std::vector<AppliedPerturbation>* applied) {
  return perturb_for(nominal, spec, rng, applied);
}

model::ComponentBuildupParams perturb(const model::ComponentBuildupParams& nominal,
                                      const UncertaintySpec& spec, Rng& rng,
                                      std::vector<AppliedPerturbation>* applied) {
  return perturb_for(nominal, spec, rng, applied);
}

}  // namespace divesim::world
