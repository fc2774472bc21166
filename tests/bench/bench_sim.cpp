// A whole 600 s open-loop run through sim::Simulation: 200 Hz physics, 50 Hz commands, telemetry
// at 10 Hz (the shipped stern_plus40 scenario). Target: <= 0.2 s wall with the Bullet plant.
// And the 600 s closed-loop dive of each vehicle, fuzzy + MRAC on the Bullet plant (fuzzy_mrac_10m,
// INFANTE, and remus_fuzzy_mrac_10m, REMUS 100, both run for 600 s), timed in turns within one
// process: BM_ClosedLoop600sRemusVsInfante alternates the two (which goes first alternates too)
// and reports the median CPU time of each and the median of the per-pair ratios REMUS / INFANTE.
//   ./build/<dir>/tests/bench/bench_sim
//   ./build/<dir>/tests/bench/bench_sim --benchmark_filter=RemusVsInfante
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include "common/paths.hpp"
#include "common/text_file.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"

namespace {

using divesim::scenario::Scenario;

Scenario scenario_with_plant(const char* plant) {
  Scenario s =
      divesim::scenario::load_scenario(divesim::common::data_path("assets/scenarios/stern_plus40.toml"));
  s.physics.plant = plant;
  return s;
}

void run_600s(benchmark::State& state, const char* plant) {
  const Scenario scenario = scenario_with_plant(plant);
  divesim::sim::Simulation sim(scenario);
  for (auto _ : state) {
    sim.reset();
    const auto status = sim.run();
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(sim.telemetry().samples.back().z);
  }
  state.counters["samples"] = static_cast<double>(sim.telemetry().samples.size());
  state.counters["physics_steps"] =
      static_cast<double>(sim.control_tick() * scenario.physics.physics_steps_per_control);
  // Simulated seconds per wall second.
  state.counters["x_real_time"] = benchmark::Counter(
      scenario.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Simulation600sBullet(benchmark::State& state) {
  run_600s(state, "bullet");
}
void BM_Simulation600sRk4(benchmark::State& state) {
  run_600s(state, "rk4");
}

BENCHMARK(BM_Simulation600sBullet)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Simulation600sRk4)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The shipped scenario with duration_s = 600, read as `divesim run` reads a file (the run's tick
// count follows from the duration on load).
Scenario closed_loop_600s(const char* name) {
  const auto file = divesim::common::data_path(std::string("assets/scenarios/") + name + ".toml");
  const std::string text = std::regex_replace(divesim::common::read_text_file(file),
                                              std::regex("\nduration_s = [0-9.]+\n"), "\nduration_s = 600\n");
  return divesim::scenario::parse_scenario(text, file.string(), file.parent_path());
}

double cpu_seconds() {  // this thread's CPU time: steadier than wall time on a shared machine
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void BM_ClosedLoop600sRemusVsInfante(benchmark::State& state) {
  divesim::sim::Simulation infante(closed_loop_600s("fuzzy_mrac_10m"));
  divesim::sim::Simulation remus(closed_loop_600s("remus_fuzzy_mrac_10m"));
  const auto timed = [](divesim::sim::Simulation& sim) {
    const double start = cpu_seconds();
    sim.reset();
    const auto status = sim.run();
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(sim.telemetry().samples.back().z);
    return cpu_seconds() - start;
  };
  std::vector<double> infante_s, remus_s, ratios;
  bool remus_first = false;
  for (auto _ : state) {
    double a = 0.0, b = 0.0;
    if (remus_first) {
      b = timed(remus);
      a = timed(infante);
    } else {
      a = timed(infante);
      b = timed(remus);
    }
    remus_first = !remus_first;
    infante_s.push_back(a);
    remus_s.push_back(b);
    ratios.push_back(b / a);
  }
  state.counters["infante_ms"] = 1e3 * median(infante_s);
  state.counters["remus_ms"] = 1e3 * median(remus_s);
  state.counters["remus_over_infante"] = median(ratios);
  state.counters["pairs"] = static_cast<double>(ratios.size());
  state.counters["infante_samples"] = static_cast<double>(infante.telemetry().samples.size());
  state.counters["remus_samples"] = static_cast<double>(remus.telemetry().samples.size());
}

BENCHMARK(BM_ClosedLoop600sRemusVsInfante)->Unit(benchmark::kMillisecond)->Iterations(15);

}  // namespace
