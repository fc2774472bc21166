// Cost of the environment per physics step: the current alone, and the strip-model wave loads of a
// 100- and a 30-component JONSWAP sea on 10 stations (docs/environment.md §4 "Cost"). Run:
//   ./build/<dir>/tests/bench/bench_env
#include <benchmark/benchmark.h>

#include "model/kinematics.hpp"
#include "support/infante.hpp"
#include "world/environment.hpp"

namespace {

using namespace divesim;

world::EnvironmentParams sea(int components) {
  world::EnvironmentParams p;
  world::IrregularSeaParams s;
  s.spectrum.kind = world::SpectrumKind::Jonswap;
  s.spectrum.significant_height = 1.25;
  s.spectrum.peak_period = 7.5;
  s.components = components;
  s.direction = 0.3;
  p.waves.irregular = s;
  return p;
}

model::Vec6 pose(double t) {
  model::Vec6 eta;
  eta << 0.5 * t, 0.0, 5.0, 0.0, -0.05, 0.2;
  return eta;
}

void BM_CurrentFlow(benchmark::State& state) {
  world::EnvironmentParams p;
  world::CurrentParams c;
  c.speed.mean = 0.3;
  c.speed.sigma = 0.05;
  p.current = c;
  world::Rng rng(1);
  world::Environment water(p, testing::infante(), rng);
  double t = 0.0;
  for (auto _ : state) {
    water.advance(0.02);
    benchmark::DoNotOptimize(water.flow(pose(t), t));
    t += 0.02;
  }
}
BENCHMARK(BM_CurrentFlow);

void BM_WaveLoads(benchmark::State& state) {
  world::Rng rng(1);
  world::Environment water(sea(static_cast<int>(state.range(0))), testing::infante(), rng);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(water.wave_loads(pose(t), t));
    t += 0.02;
  }
}
BENCHMARK(BM_WaveLoads)->Arg(100)->Arg(30);

// The same 10 stations evaluated point by point (one sin/cos pair and one exp per component and
// station): what the strip model cost before it evaluated the field along the hull in one pass.
void BM_WavePointByPoint(benchmark::State& state) {
  world::Rng rng(1);
  world::Environment water(sea(static_cast<int>(state.range(0))), testing::infante(), rng);
  const world::HullStations& hull = water.hull();
  double t = 0.0;
  for (auto _ : state) {
    const model::Vec6 eta = pose(t);
    const model::Vec3 axis = model::rotation_zyx(eta(3), eta(4), eta(5)).col(0);
    for (double x : hull.x) benchmark::DoNotOptimize(water.waves().motion(eta.head<3>() + x * axis, t));
    t += 0.02;
  }
}
BENCHMARK(BM_WavePointByPoint)->Arg(100)->Arg(30);

}  // namespace
