// Cost of the physics tick: the force module alone, one Bullet step with and without it, and whole
// 600 s open-loop runs at 200 Hz. Targets (physics brief): a 600 s run in <= 0.2 s wall, and the
// force module (+ telemetry) costing no more than the bare Bullet step.
#include <benchmark/benchmark.h>

#include <numbers>
#include <vector>

#include "model/component_buildup.hpp"
#include "model/hydrodynamics.hpp"
#include "model/remus100.hpp"
#include "physics/bullet_plant.hpp"
#include "physics/hull_world.hpp"
#include "physics/rk4_plant.hpp"
#include "support/infante.hpp"
#include "telemetry/telemetry.hpp"

namespace {

using namespace divesim;
constexpr double kDt = 0.005;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr long kTicks600s = 120000;

model::RigidState cruise() {
  model::RigidState s;
  s.eta << 0.0, 0.0, 100.0, 0.01, -0.05, 0.3;
  s.nu << 1.3, 0.05, 0.02, 0.01, -0.01, -0.03;
  return s;
}

// The manoeuvre of the agreement test: 100 N, stern +10 deg then -10 deg, rudder 10 deg.
model::ActuatorState manoeuvre(long tick) {
  return {tick < 20000 ? 10.0 * kDeg : -10.0 * kDeg, 10.0 * kDeg, 100.0};
}

void BM_ForceModule(benchmark::State& state) {
  const model::Hydrodynamics hydro(testing::infante());
  const model::RigidState s = cruise();
  const model::ActuatorState act{0.1, 0.05, 100.0};
  const model::Flow flow;
  for (auto _ : state) {
    benchmark::DoNotOptimize(hydro.acceleration(s.eta, s.nu, act, flow));
  }
}
BENCHMARK(BM_ForceModule);

// The component build-up model (REMUS 100) on the same state, still water, as BM_ForceModule.
void BM_ForceModuleRemus(benchmark::State& state) {
  const model::ComponentBuildup remus(model::remus100_params());
  const model::RigidState s = cruise();
  model::ActuatorState act;
  act.stern = 0.1;
  act.rudder = 0.05;
  act.propeller_rpm = 1300.0;
  const model::Flow flow;
  for (auto _ : state) {
    benchmark::DoNotOptimize(remus.acceleration(s.eta, s.nu, act, flow));
  }
}
BENCHMARK(BM_ForceModuleRemus);

// The floor: the same Bullet world (hull + seabed) stepped with no force callback.
void BM_BareBulletStep(benchmark::State& state) {
  const model::VehicleParams p = testing::infante();
  physics::HullWorld world(p.mass, p.inertia, physics::PlantOptions{});
  world.set_state(cruise());
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.world().stepSimulation(kDt, 0));
  }
}
BENCHMARK(BM_BareBulletStep);

void BM_BulletStepWithForceModule(benchmark::State& state) {
  physics::BulletPlant plant(testing::infante(), physics::PlantOptions{});
  plant.reset(cruise());
  const model::ActuatorState act{0.0, 0.0, 35.4 * 1.3 * 1.3};
  for (auto _ : state) {
    plant.step(act, {}, kDt);
  }
  benchmark::DoNotOptimize(plant.state());
}
BENCHMARK(BM_BulletStepWithForceModule);

void BM_Rk4Step(benchmark::State& state) {
  physics::Rk4Plant plant(testing::infante());
  plant.reset(cruise());
  const model::ActuatorState act{0.0, 0.0, 35.4 * 1.3 * 1.3};
  for (auto _ : state) {
    plant.step(act, {}, kDt);
  }
  benchmark::DoNotOptimize(plant.state());
}
BENCHMARK(BM_Rk4Step);

telemetry::Sample record(double t, const model::RigidState& s, const model::ActuatorState& a) {
  telemetry::Sample out;
  out.t = t;
  out.x = s.eta(0);
  out.y = s.eta(1);
  out.z = s.eta(2);
  out.roll = s.eta(3);
  out.pitch = s.eta(4);
  out.yaw = s.eta(5);
  out.u = s.nu(0);
  out.v = s.nu(1);
  out.w = s.nu(2);
  out.p = s.nu(3);
  out.q = s.nu(4);
  out.r = s.nu(5);
  out.stern = a.stern;
  out.rudder = a.rudder;
  out.thrust = a.thrust;
  return out;
}

// A whole 600 s run at 200 Hz; with_telemetry also records one sim::Sample per tick as the
// simulation loop does.
template <class PlantT>
void run_600s(benchmark::State& state, PlantT& plant, bool with_telemetry) {
  std::vector<telemetry::Sample> samples;
  for (auto _ : state) {
    plant.reset(cruise());
    samples.clear();
    if (with_telemetry) samples.reserve(kTicks600s);
    for (long k = 0; k < kTicks600s; ++k) {
      const model::ActuatorState act = manoeuvre(k);
      plant.step(act, {}, kDt);
      if (with_telemetry) samples.push_back(record(static_cast<double>(k + 1) * kDt, plant.state(), act));
    }
    benchmark::DoNotOptimize(plant.state());
    benchmark::DoNotOptimize(samples.data());
  }
  state.counters["ticks/s"] =
      benchmark::Counter(static_cast<double>(kTicks600s), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Run600sBullet(benchmark::State& state) {
  physics::BulletPlant plant(testing::infante(), physics::PlantOptions{});
  run_600s(state, plant, state.range(0) != 0);
}
BENCHMARK(BM_Run600sBullet)->Arg(0)->Arg(1)->ArgName("telemetry")->Unit(benchmark::kMillisecond);

void BM_Run600sRk4(benchmark::State& state) {
  physics::Rk4Plant plant(testing::infante());
  run_600s(state, plant, state.range(0) != 0);
}
BENCHMARK(BM_Run600sRk4)->Arg(0)->Arg(1)->ArgName("telemetry")->Unit(benchmark::kMillisecond);

}  // namespace
