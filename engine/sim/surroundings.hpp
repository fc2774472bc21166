// The world around one run and what its controller gets to see, built from a Scenario's
// [environment], [sensors], [estimator] and [uncertainty] (sim/disturbance_config.hpp):
//
//   plant_parameters(scenario)   the plant's VehicleParams: the vehicle, or with [uncertainty] its
//                                plant_nominal perturbed by one draw (the controllers keep the vehicle)
//   Surroundings::flow(...)      every physics step: the current (Gauss-Markov processes advanced by
//                                one step) plus the strip-model wave loads, evaluated every
//                                physics_steps_per_wave_update steps (at both ends of the interval,
//                                for the pose at its start) and interpolated linearly in between
//   Surroundings::measure(...)   every control tick: sensor readings through the estimator, the true
//                                state with the speed through the water in a current, or nullptr
//
// Randomness: one std::mt19937_64 seeded with the scenario seed hands a child stream each to the
// uncertainty draw, the environment (current noise, wave phases) and the sensors, always in that order
// and whether or not each is used, so switching one on or off never changes the others' draws.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "model/types.hpp"
#include "model/vehicle_params.hpp"
#include "scenario/scenario.hpp"
#include "world/environment.hpp"
#include "world/sensors.hpp"
#include "world/state_estimator.hpp"
#include "world/uncertainty.hpp"

namespace divesim::sim {

struct RunStreams {
  world::Rng uncertainty, environment, sensors;
  explicit RunStreams(std::uint64_t seed);
};

// The plant of this run (see above); `applied`, when given, receives what was drawn.
// For a build-up vehicle the perturbations apply to its model::ComponentBuildupParams instead
// (plant_buildup_parameters, the same draw); plant_parameters then returns the nominal stand-in,
// which the strip wave model takes its hull from, and fills `applied` with that draw.
model::VehicleParams plant_parameters(const scenario::Scenario& scenario,
                                      std::vector<world::AppliedPerturbation>* applied = nullptr);
// The build-up plant of this run: the vehicle's parameters, perturbed by [uncertainty]; none for a
// coefficient vehicle.
std::optional<model::ComponentBuildupParams> plant_buildup_parameters(
    const scenario::Scenario& scenario, std::vector<world::AppliedPerturbation>* applied = nullptr);

class Surroundings {
 public:
  // plant: the run's plant parameters (plant_parameters(scenario)); the wave strip model takes the
  // hull's volume and added mass from them.
  Surroundings(const scenario::Scenario& scenario, const model::VehicleParams& plant);
  ~Surroundings();
  Surroundings(const Surroundings&) = delete;
  Surroundings& operator=(const Surroundings&) = delete;

  // Back to t = 0: the same current noise, sensor noise and estimator start again.
  void reset();

  // The water over the physics step that starts at physics_tick (time t, state at its start). Call
  // once per step in order from tick 0: each call advances the current by one step.
  model::Flow flow(std::int64_t physics_tick, double t, const model::RigidState& state);
  // What the controller is told at time t: the sensor readings of the state (nu_dot: the plant's last
  // body acceleration, for the accelerometer) through the estimator, which steps by dt. Velocities
  // are through the water (env::TrueMotion::current_body), so in a current without [sensors] this is
  // the true state with u, v, w relative to the water. nullptr without sensors and current (the
  // command source then uses the true state). The pointer stays valid until the next call.
  const control::Measurement* measure(double t, const model::RigidState& state, const model::Vec6& nu_dot,
                                      double dt);

  const world::Environment* environment() const { return environment_.get(); }  // nullptr in still water
  bool has_sensors() const { return sensors_ != nullptr; }

  // Telemetry columns (names with units), fixed for the lifetime: what the controller was told (with
  // sensors), the current's speed and direction, the wave elevation above the CG and the held wave
  // heave force and pitch moment (with waves). Values are of the last flow() and measure() calls.
  const std::vector<std::string>& signal_names() const { return signal_names_; }
  void signal_values(std::span<double> out) const;

 private:
  std::int64_t steps_per_wave_update_;
  double step_;
  std::unique_ptr<world::Environment> environment_;
  std::unique_ptr<world::SensorSuite> sensors_;
  std::unique_ptr<world::StateEstimator> estimator_;

  // The wave loads at the start and the end of the current update interval, and what was applied last.
  world::WaveLoads waves_start_, waves_end_, waves_now_;
  control::Measurement measured_;
  model::Vec3 cg_ = model::Vec3::Zero();  // where the last flow() was evaluated (NED)
  double flow_t_ = 0.0;
  std::vector<std::string> signal_names_;
};

}  // namespace divesim::sim
