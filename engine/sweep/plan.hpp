// The part of a sweep definition its results need to be summarised: names of the axes, sample count,
// envelope grid, comparisons, failure limits. Written beside every result and every shard as
// plan.toml, so `divesim sweep merge` can summarise shards without the sweep file, its base scenario
// or the vehicle (which a cluster job may have seen at other paths).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/definition.hpp"

namespace divesim::sweep {

struct SweepPlan {
  std::string name, description;
  std::uint64_t seed = 1;
  std::int64_t samples = 1;
  double envelope_rate = 1.0;  // [Hz]
  double final_window = 30.0;  // [s]
  FailureLimits failures;
  std::vector<std::string> controllers, manoeuvres, disturbances;  // labels, in case order
  // Per manoeuvre, the depth reference it tracks (for the envelope figures): its start depth and
  // [[reference.depth]] points.
  std::vector<double> start_depths;  // [m]
  std::vector<std::vector<scenario::DepthPoint>> depth_points;
  std::vector<std::string> perturbed;  // plant parameters drawn
  std::vector<SweepComparison> comparisons;
  std::vector<double> case_durations;  // [s], per case index

  std::size_t case_count() const { return controllers.size() * manoeuvres.size() * disturbances.size(); }
  std::int64_t run_count() const { return static_cast<std::int64_t>(case_count()) * samples; }
  std::string case_id(std::size_t case_index) const;  // "<controller>__<manoeuvre>__<disturbance>"
  std::size_t controller_of(std::size_t case_index) const;
  std::size_t manoeuvre_of(std::size_t case_index) const;
  std::size_t disturbance_of(std::size_t case_index) const;
  // t_k = k / envelope_rate, k = 0 .. duration * envelope_rate.
  std::vector<double> envelope_times(std::size_t case_index) const;
};

// The envelope time grid of a run of this duration [s] at this rate [Hz]: t_k = k / rate for
// k = 0 .. floor(duration * rate).
std::vector<double> envelope_grid(double duration, double rate);

SweepPlan plan_of(const SweepDefinition& def);
std::string plan_toml(const SweepPlan& plan);
// Throws InputError for a file that is not a plan this version wrote.
SweepPlan read_plan(const std::filesystem::path& path);
SweepPlan parse_plan(std::string_view text, const std::string& display_name);

}  // namespace divesim::sweep
