// A whole 600 s open-loop run through sim::Simulation: 200 Hz physics, 50 Hz commands, telemetry
// at 10 Hz (the shipped stern_plus40 scenario). Target: <= 0.2 s wall with the Bullet plant.
//   ./build/<dir>/tests/bench/bench_sim
#include <benchmark/benchmark.h>

#include "common/paths.hpp"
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

}  // namespace
