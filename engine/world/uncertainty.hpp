// Model uncertainty for Monte Carlo runs: the plant gets perturbed VehicleParams while the
// controllers keep the nominal ones. Each perturbation names one parameter ("hydro.M_uw", "mass",
// "inertia.y", "r_B.z", "delta_weight", ...; parameter_names() lists them all) and draws
//   relative: value * (1 + amount_percent/100 * d)      absolute: value + amount * d
// with d uniform on (-1, 1) or standard normal truncated (by redrawing) to |d| <= clip_sigmas.
// So a perturbed value always lies within nominal ± amount (uniform) or ± clip_sigmas * amount
// (normal).
//
// A build-up vehicle (model::ComponentBuildupParams, REMUS 100) has its own names, after its vehicle
// file's keys ("hull.drag_coefficient", "stern.lift_slope", "propeller.kt0", "r_G.z", ...;
// buildup_parameter_names()): a perturbation scales or shifts that one entry of the build-up
// parameters, and the model derives everything else from them (a perturbed hull.length changes the
// spheroid's mass and added mass too), as the coefficient table's entries feed Hydrodynamics.
//
// Y_rdot and N_vdot are one parameter, and so are Z_qdot and M_wdot: an ideal fluid requires each
// pair equal (docs/model.md §1.3), so perturbing either name sets both to the same drawn value and
// naming both is an error.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "model/component_buildup_params.hpp"
#include "model/vehicle_params.hpp"
#include "world/random.hpp"

namespace divesim::world {

enum class PerturbationMode { Relative, Absolute };
enum class PerturbationDistribution { Uniform, Normal };

struct Perturbation {
  std::string parameter;  // e.g. "hydro.M_uw"
  PerturbationMode mode = PerturbationMode::Relative;
  PerturbationDistribution distribution = PerturbationDistribution::Uniform;
  // Relative: percent of the nominal value (half-width for uniform, sigma for normal) [%].
  // Absolute: the same in the parameter's own SI unit.
  double amount = 0.0;
  double clip_sigmas = 3.0;  // normal only: |d| <= clip_sigmas
  bool operator==(const Perturbation&) const = default;
};

struct UncertaintySpec {
  std::vector<Perturbation> perturbations;  // applied in order, one draw sequence from the rng
  bool operator==(const UncertaintySpec&) const = default;
};

struct AppliedPerturbation {
  std::string parameter;
  double nominal = 0.0;
  double perturbed = 0.0;
};

// Every name perturb() accepts.
std::vector<std::string> parameter_names();
// The other name of an added-mass cross pair ("hydro.N_vdot" <-> "hydro.Y_rdot", "hydro.M_wdot" <->
// "hydro.Z_qdot"), or "" for a parameter that is not in one.
std::string_view linked_parameter(std::string_view parameter);
// What a spec may name once: the parameter, or for a cross pair the pair (either of its names gives
// the same key).
std::string perturbation_key(std::string_view parameter);
// "\"<parameter>\" is perturbed twice", naming the pair when the parameter is in one.
std::string perturbed_twice_message(std::string_view parameter);
// Throws std::invalid_argument for unknown names (with the nearest valid name), negative or
// non-finite amounts, relative perturbations of a parameter that is 0 in `nominal` (they would do
// nothing), duplicates and clip_sigmas outside (0, 10].
void validate(const UncertaintySpec& spec, const model::VehicleParams& nominal);

// The perturbed plant parameters. Throws std::invalid_argument if a draw makes the mass, an inertia,
// the length or the water density non-positive. `applied`, when given, receives what was drawn.
model::VehicleParams perturb(const model::VehicleParams& nominal, const UncertaintySpec& spec, Rng& rng,
                             std::vector<AppliedPerturbation>* applied = nullptr);

// The same for a build-up vehicle, with its own names.
std::vector<std::string> buildup_parameter_names();
void validate(const UncertaintySpec& spec, const model::ComponentBuildupParams& nominal);
model::ComponentBuildupParams perturb(const model::ComponentBuildupParams& nominal,
                                      const UncertaintySpec& spec, Rng& rng,
                                      std::vector<AppliedPerturbation>* applied = nullptr);

}  // namespace divesim::world
