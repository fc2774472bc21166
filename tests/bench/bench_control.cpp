// Controller cost: one update() of each registered depth/pitch controller (with its signals read,
// as the simulation does every tick), and a whole 600 s closed-loop run through sim::Simulation
// (200 Hz physics, 50 Hz control, 10 Hz telemetry) for the fuzzy + MRAC cascade, pid and backstepping;
// and the fuzzy inference alone, fast path against fuzzylite.
//   ./build/<dir>/tests/bench/bench_control
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "common/paths.hpp"
#include "control/fuzzy_depth.hpp"
#include "control/registry.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace divesim;

void BM_ControllerUpdate(benchmark::State& state, const char* name) {
  auto c = control::create_controller(name);
  std::vector<double> signals(c->signals().size());
  control::Measurement m;
  m.u = 0.5;
  control::Reference ref;
  ref.z = 3.0;
  ref.theta = 0.05;
  double t = 0;
  for (auto _ : state) {
    // A slowly moving state, so the fuzzy inputs sweep their sets rather than sit in one.
    t += 0.02;
    m.z = 1.5 + std::sin(0.01 * t);
    m.z_dot = 0.01 * std::cos(0.01 * t);
    m.theta = 0.05 * std::sin(0.02 * t);
    const control::Output out = c->update(m, ref, {}, 0.02);
    c->signal_values(signals);
    benchmark::DoNotOptimize(out);
    benchmark::DoNotOptimize(signals.data());
  }
}
BENCHMARK_CAPTURE(BM_ControllerUpdate, fuzzy_mrac, "fuzzy_mrac");
BENCHMARK_CAPTURE(BM_ControllerUpdate, fuzzy, "fuzzy");
BENCHMARK_CAPTURE(BM_ControllerUpdate, mrac_mit, "mrac_mit");
BENCHMARK_CAPTURE(BM_ControllerUpdate, mrac_lyapunov, "mrac_lyapunov");
BENCHMARK_CAPTURE(BM_ControllerUpdate, backstepping, "backstepping");
BENCHMARK_CAPTURE(BM_ControllerUpdate, backstepping_adaptive, "backstepping_adaptive");
BENCHMARK_CAPTURE(BM_ControllerUpdate, pid, "pid");

// The fuzzy static map alone, through FuzzyFastInference and through fuzzylite's Engine::process()
// (the same numbers, bit for bit): what the fast path saves per update.
void BM_FuzzyInference(benchmark::State& state, bool through_fuzzylite) {
  control::FuzzyDepth f(common::data_path(control::FuzzyDepth::kDefaultRuleBase));
  double t = 0;
  for (auto _ : state) {
    t += 0.02;
    const double e = 0.9 * std::sin(0.01 * t), edot = 0.5 * std::cos(0.013 * t);
    benchmark::DoNotOptimize(through_fuzzylite ? f.evaluate_with_fuzzylite(e, edot) : f.evaluate(e, edot));
  }
}
BENCHMARK_CAPTURE(BM_FuzzyInference, fast, false);
BENCHMARK_CAPTURE(BM_FuzzyInference, fuzzylite, true);

void BM_ClosedLoop600s(benchmark::State& state, const char* controller) {
  scenario::Scenario s = scenario::load_scenario(common::data_path("assets/scenarios/fuzzy_mrac_10m.toml"));
  s.duration = 600.0;
  s.control_ticks = static_cast<std::int64_t>(s.duration * s.physics.control_rate + 0.5);
  if (s.control->controller != controller) {
    s.control->controller = controller;
    s.control->params.clear();
  }
  sim::Simulation sim(s);
  for (auto _ : state) {
    sim.reset();
    benchmark::DoNotOptimize(sim.run());
    benchmark::DoNotOptimize(sim.telemetry().samples.back().z);
  }
  state.counters["x_real_time"] =
      benchmark::Counter(s.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_ClosedLoop600s, fuzzy_mrac, "fuzzy_mrac")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_ClosedLoop600s, pid, "pid")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_ClosedLoop600s, backstepping, "backstepping")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
