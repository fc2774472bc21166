// The simulation check: an accepted scenario run for a bounded time (needs divesim_sim).
#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "common/input_error.hpp"
#include "fuzz/fuzz_checks.hpp"
#include "sim/simulation.hpp"

namespace divesim::fuzz {
namespace {

// The state and the applied actuators; with commands too unless `last_of_failed`: a run stopped by a
// non-finite command (tests/unit/sim/test_simulation.cpp) records that command in its last sample.
bool finite_sample(const telemetry::Sample& s, bool last_of_failed) {
  // depth_ref, pitch_cmd and speed_ref are NaN by design when there is no such reference; the
  // controllers' own signals are not checked.
  for (const double v : {s.t, s.x, s.y, s.z, s.roll, s.pitch, s.yaw, s.u, s.v, s.w, s.p, s.q, s.r, s.stern,
                         s.rudder, s.thrust, s.propeller_rpm}) {
    if (!std::isfinite(v)) return false;
  }
  if (last_of_failed) return true;
  for (const double v : {s.stern_cmd, s.rudder_cmd, s.thrust_cmd, s.propeller_rpm_cmd}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

bool bound_for_fuzzing(scenario::Scenario& s) {
  const std::int64_t steps_per_tick = s.physics.physics_steps_per_control;
  const double period = s.control_period();
  if (steps_per_tick > kSimMaxSteps || period > kSimMaxTime) return false;
  const std::int64_t ticks = std::min(
      {s.control_ticks, kSimMaxSteps / steps_per_tick, static_cast<std::int64_t>(kSimMaxTime / period)});
  s.control_ticks = std::max<std::int64_t>(ticks, 1);
  s.duration = static_cast<double>(s.control_ticks) * period;
  auto& sea = s.environment.params;
  if (sea.waves.irregular)
    sea.waves.irregular->components = std::min(sea.waves.irregular->components, kSimMaxWaveComponents);
  if (sea.waves.regular.size() > static_cast<std::size_t>(kSimMaxWaveComponents))
    sea.waves.regular.resize(kSimMaxWaveComponents);
  sea.hull.stations = std::min(sea.hull.stations, kSimMaxHullStations);
  return true;
}

void check_sim(std::string_view text) {
  check_sim_with(text, [](const scenario::Scenario& s) { return std::make_unique<sim::Simulation>(s); });
}

void check_sim_with(std::string_view text, const MakeSimulation& make) {
  scenario::Scenario s;
  try {
    s = parse_scenario(text);
  } catch (const common::InputError&) {
    return;
  }
  if (!bound_for_fuzzing(s)) return;
  sim::RunStatus status = sim::RunStatus::Running;
  std::string stop_reason;
  bool finite = true;
  std::int64_t ticks = 0;
  try {
    const std::unique_ptr<sim::Simulation> simulation = make(s);
    status = simulation->run();
    ticks = simulation->control_tick();
    const telemetry::Telemetry& t = simulation->telemetry();
    stop_reason = t.stop_reason;
    const bool failed = status == sim::RunStatus::Failed;
    for (std::size_t i = 0; i < t.samples.size(); ++i)
      finite = finite && finite_sample(t.samples[i], failed && i + 1 == t.samples.size());
    finite = finite && finite_sample(simulation->current(), failed);
    if (status == sim::RunStatus::Failed && t.complete)
      throw Finding{"a failed run's telemetry is marked complete"};
  } catch (const Finding&) {
    throw;
  } catch (const std::exception& e) {
    throw Finding{std::string("an accepted scenario's run throws: ") + e.what()};
  }
  if (status == sim::RunStatus::Running) throw Finding{"the run returned while still running"};
  if (status == sim::RunStatus::Finished && ticks != s.control_ticks)
    throw Finding{"the run finished before its last control tick"};
  // The stop `divesim run` reports with exit status 3 names the time and the cause.
  if (status == sim::RunStatus::Failed && stop_reason.find(" at t = ") == std::string::npos)
    throw Finding{"a run stopped early without a located reason: '" + stop_reason + "'"};
  if (!finite) throw Finding{"a run recorded a non-finite state, actuator or command"};
}

}  // namespace divesim::fuzz
