// Running the runs of a sweep (sweep_definition.hpp): run index i is sample i % samples of case
// i / samples, seeded with sample_seed(sweep seed, sample). A run is a pure function of the sweep and
// its index, so the result does not depend on the number of threads, on the order the runs finish in
// or on how the runs are split into shards.
//
// What a run leaves behind (RunRecord) is small: the figures of merit of its depth response
// (sim/metrics.hpp), the failure kinds it met, the plant parameters it drew, and its depth and pitch
// on the sweep's envelope time grid. The full telemetry is dropped as soon as these are taken.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/definition.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::sweep {

// The run metrics, in record order, with SI units in the names; lower is better for each of them in
// a comparison (the steady error enters as its magnitude).
//   t90_s, settling_5_s, settling_2_s      sim::StepResponse of the depth (NaN: never reached)
//   overshoot_pct, steady_error_m          signed steady error (target - mean z over the final window)
//   abs_steady_error_m, iae_m_s
//   pitch_excursion_rad                    max |theta|
//   stern_travel_rad, stern_saturated_fraction
//   min_depth_m                            the shallowest the vehicle came
const std::vector<std::string_view>& run_metric_names();

// Failure kinds, in the order records list them.
//   stopped      the simulation stopped before its duration: a non-finite state, or the plant's
//                guard when the hull left the water (Telemetry::stop_reason; `divesim sweep --run I`)
//   broached     shallower than failures.min_depth_m
//   pitch_limit  |theta| beyond failures.max_pitch_deg
//   not_settled  |steady error| beyond failures.settle_band_m
const std::vector<std::string_view>& failure_kind_names();

struct RunRecord {
  std::int64_t index = 0;
  std::size_t case_index = 0;
  std::int64_t sample = 0;
  std::uint64_t seed = 0;
  bool complete = true;               // the simulation reached its duration
  std::vector<std::string> failures;  // kinds met, in failure_kind_names() order; empty: a good run
  std::vector<double> metrics;        // run_metric_names() order
  std::vector<double> plant;          // drawn values of SweepDefinition::perturbed, in order
  std::vector<double> depth, pitch;   // on the envelope grid [m], [rad]; NaN after an early stop
};

// The scenario of run `index` (the case's, with the run's seed).
scenario::Scenario run_scenario(const SweepDefinition& def, std::int64_t index);

// Simulates run `index` and reduces it to its record. telemetry, when given, receives the run's
// full telemetry (`divesim sweep --run`).
RunRecord run_one(const SweepDefinition& def, std::int64_t index, telemetry::Telemetry* telemetry = nullptr);

// The record of a finished (or stopped) run, from its telemetry: what run_one does after simulating.
RunRecord reduce_run(const SweepDefinition& def, std::int64_t index, const telemetry::Telemetry& telemetry,
                     std::vector<double> plant);

// Thrown by run_sweep when should_stop() said so: the runs under way finished, no more were started.
class SweepInterrupted : public std::runtime_error {
 public:
  SweepInterrupted() : std::runtime_error("sweep interrupted") {}
};

// Runs the given indices on `threads` threads (>= 1), returning the records in the order of
// `indices`. progress(done, total) is called from the worker threads after each run, serialised;
// should_stop() before each run. Throws the first exception a run threw, after the other threads
// have stopped.
std::vector<RunRecord> run_sweep(const SweepDefinition& def, std::span<const std::int64_t> indices,
                                 unsigned threads,
                                 const std::function<void(std::size_t, std::size_t)>& progress = {},
                                 const std::function<bool()>& should_stop = {});

}  // namespace divesim::sweep
