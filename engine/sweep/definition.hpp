// A Monte Carlo robustness sweep (docs/sweeps.md): a base scenario, and the axes
//   controllers x manoeuvres x disturbances      -> cases (every combination)
//   x samples                                    -> runs (each with its own seed)
// plus the model uncertainty every run draws from its seed. Sweep files are TOML and read with the
// same checked reader and the same section parsers as scenarios: a [[controller]] entry is a
// [control] section, a [[manoeuvre]] holds [initial] and [reference], a [[disturbance]] holds
// [environment], [sensors] and [estimator], and [uncertainty] is the scenario section. Every case is
// turned into a complete scenario, written out and loaded back, so it is checked exactly like a
// scenario file and `divesim run` can repeat any run of the sweep.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/units.hpp"
#include "scenario/scenario.hpp"

namespace divesim::sweep {

// When a run counts as failed, and how (a run may fail in several ways at once).
struct FailureLimits {
  double max_pitch = common::deg_to_rad(30.0);  // |theta| beyond: "pitch_limit" [rad]
  double min_depth = 0.5;                       // shallower than this: "broached" [m]
  double settle_band = 0.5;                     // |steady-state depth error| beyond: "not_settled" [m]
};

struct SweepController {
  std::string label;                // unique; defaults to the controller's registry name
  scenario::ControlConfig control;  // the entry read as a [control] section
};

struct SweepManoeuvre {
  std::string name;
  std::optional<scenario::InitialState> initial;  // absent: the base scenario's
  scenario::ReferenceConfig reference;            // at least one [[reference.depth]]
  std::optional<double> duration;                 // [s]; absent: the base scenario's
};

struct SweepDisturbance {
  std::string name;
  std::optional<scenario::EnvironmentConfig> environment;  // absent: the base scenario's
  std::optional<scenario::SensorsConfig> sensors;  // [sensors] + [estimator]; absent: the base scenario's
};

// A paired comparison the summary reports: on every sample (same plant, same sea) of every
// manoeuvre x disturbance, does `better` have the lower `metric` than `baseline`?
struct SweepComparison {
  std::string better, baseline;    // controller labels
  std::string metric = "iae_m_s";  // a run metric (sweep_run.hpp), lower is better
};

struct SweepCase {
  std::size_t controller = 0, manoeuvre = 0, disturbance = 0;
  std::string id;               // "<controller>__<manoeuvre>__<disturbance>"
  scenario::Scenario scenario;  // complete and checked; its seed is replaced per run
  std::string scenario_toml;    // its resolved text (the seed of sample 0)
};

struct SweepDefinition {
  std::string name, description;
  std::filesystem::path source;
  std::uint64_t seed = 1;
  std::int64_t samples = 1;    // runs per case
  double envelope_rate = 1.0;  // time grid of the depth and pitch bands [Hz]
  double final_window = 30.0;  // steady-state error: mean over this trailing span [s]
  FailureLimits failures;
  std::vector<SweepController> controllers;
  std::vector<SweepManoeuvre> manoeuvres;
  std::vector<SweepDisturbance> disturbances;
  std::vector<SweepComparison> comparisons;
  std::vector<std::string> perturbed;  // plant parameters the uncertainty draws, in draw order
  // Case index = (controller * manoeuvres + manoeuvre) * disturbances + disturbance.
  std::vector<SweepCase> cases;

  std::int64_t run_count() const { return static_cast<std::int64_t>(cases.size()) * samples; }
};

// Loads and checks a sweep file; relative paths (scenario, rule bases) are relative to its
// directory. Throws InputError (file:line:column) for anything wrong, including a case that does
// not make a valid scenario (its messages name the case).
SweepDefinition load_sweep(const std::filesystem::path& path);
SweepDefinition parse_sweep(std::string_view text, const std::string& display_name,
                            const std::filesystem::path& base_dir);

// The seed of sample s of a sweep seeded with sweep_seed: std::seed_seq over both (fully specified by
// the standard), 63 bits so that it fits a scenario file's seed key. It depends on the sample only,
// not on the case: every controller, manoeuvre and disturbance meets the same plants and the same
// seas (common random numbers), so the controllers are compared pairwise on equal terms.
std::uint64_t sample_seed(std::uint64_t sweep_seed, std::int64_t sample);

}  // namespace divesim::sweep
