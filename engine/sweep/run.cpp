#include "sweep/run.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "common/number_format.hpp"
#include "sim/simulation.hpp"
#include "sim/surroundings.hpp"
#include "sweep/plan.hpp"
#include "telemetry/metrics.hpp"

namespace divesim::sweep {
namespace {

std::int64_t samples_per_envelope_point(const SweepDefinition& def, const scenario::Scenario& s) {
  return static_cast<std::int64_t>(std::llround(s.physics.output_rate / def.envelope_rate));
}

}  // namespace

const std::vector<std::string_view>& run_metric_names() {
  static const std::vector<std::string_view> names = {
      "t90_s",          "settling_5_s",        "settling_2_s",     "overshoot_pct",
      "steady_error_m", "abs_steady_error_m",  "iae_m_s",          "rms_error_m",
      "max_error_m",    "pitch_excursion_rad", "stern_travel_rad", "stern_saturated_fraction",
      "min_depth_m"};
  return names;
}

const std::vector<std::string_view>& failure_kind_names() {
  static const std::vector<std::string_view> names = {"stopped", "broached", "pitch_limit", "not_settled"};
  return names;
}

scenario::Scenario run_scenario(const SweepDefinition& def, std::int64_t index) {
  if (index < 0 || index >= def.run_count()) throw std::out_of_range("sweep: run index out of range");
  const auto case_index = static_cast<std::size_t>(index / def.samples);
  scenario::Scenario s = def.cases[case_index].scenario;
  s.seed = sample_seed(def.seed, index % def.samples);
  return s;
}

RunRecord reduce_run(const SweepDefinition& def, std::int64_t index, const telemetry::Telemetry& telemetry,
                     std::vector<double> plant) {
  RunRecord r;
  r.index = index;
  r.case_index = static_cast<std::size_t>(index / def.samples);
  r.sample = index % def.samples;
  r.seed = sample_seed(def.seed, r.sample);
  r.complete = telemetry.complete;
  r.plant = std::move(plant);
  const scenario::Scenario& s = def.cases[r.case_index].scenario;

  const telemetry::RunMetrics m =
      telemetry::compute_metrics(telemetry, s.actuators.limits.stern.angle_limit, def.final_window);
  const telemetry::StepResponse d = m.depth.value_or(telemetry::StepResponse{});
  double min_depth = std::numeric_limits<double>::infinity();
  for (const telemetry::Sample& x : telemetry.samples) min_depth = std::min(min_depth, x.z);
  const double abs_error = std::abs(d.steady_state_error);
  r.metrics = {d.rise_time,
               d.settling_time_5,
               d.settling_time_2,
               d.overshoot,
               d.steady_state_error,
               abs_error,
               d.iae,
               d.rms_error,
               d.max_error,
               m.pitch_excursion,
               m.stern_travel,
               m.stern_saturated_fraction,
               min_depth};

  const FailureLimits& f = def.failures;
  const bool failed[] = {!telemetry.complete, min_depth<f.min_depth, m.pitch_excursion> f.max_pitch,
                         !(abs_error <= f.settle_band)};
  for (std::size_t k = 0; k < failure_kind_names().size(); ++k)
    if (failed[k]) r.failures.emplace_back(failure_kind_names()[k]);

  // Depth and pitch on the envelope grid: every n-th telemetry sample (the output rate is a whole
  // multiple of the envelope rate, checked on load).
  const std::size_t points = envelope_grid(s.duration, def.envelope_rate).size();
  const auto every = static_cast<std::size_t>(samples_per_envelope_point(def, s));
  r.depth.assign(points, common::kNaN);
  r.pitch.assign(points, common::kNaN);
  for (std::size_t k = 0; k < points && k * every < telemetry.samples.size(); ++k) {
    r.depth[k] = telemetry.samples[k * every].z;
    r.pitch[k] = telemetry.samples[k * every].pitch;
  }
  return r;
}

RunRecord run_one(const SweepDefinition& def, std::int64_t index, telemetry::Telemetry* telemetry) {
  const scenario::Scenario s = run_scenario(def, index);
  std::vector<world::AppliedPerturbation> applied;
  (void)sim::plant_parameters(s, &applied);  // the same draw the simulation's plant makes
  std::vector<double> plant;
  for (const auto& a : applied) plant.push_back(a.perturbed);
  sim::Simulation simulation(s);
  simulation.run();
  RunRecord r = reduce_run(def, index, simulation.telemetry(), std::move(plant));
  if (telemetry) *telemetry = simulation.take_telemetry();
  return r;
}

std::vector<RunRecord> run_sweep(const SweepDefinition& def, std::span<const std::int64_t> indices,
                                 unsigned threads,
                                 const std::function<void(std::size_t, std::size_t)>& progress,
                                 const std::function<bool()>& should_stop) {
  std::vector<RunRecord> records(indices.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards done, error and the progress callback
  std::size_t done = 0;
  std::exception_ptr error;
  bool interrupted = false;
  auto worker = [&] {
    for (std::size_t i = next++; i < indices.size() && !stop; i = next++) {
      if (should_stop) {
        const std::lock_guard lock(mutex);
        if (should_stop()) {
          interrupted = true;
          stop = true;
          return;
        }
      }
      try {
        records[i] = run_one(def, indices[i]);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
      const std::lock_guard lock(mutex);
      ++done;
      if (progress) progress(done, indices.size());
    }
  };
  const unsigned n = std::max(
      1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(indices.size(), 1))));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (interrupted) throw SweepInterrupted();
  return records;
}

}  // namespace divesim::sweep
