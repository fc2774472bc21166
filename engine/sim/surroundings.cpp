#include "sim/surroundings.hpp"

#include <stdexcept>

#include "model/kinematics.hpp"

namespace divesim::sim {

RunStreams::RunStreams(std::uint64_t seed) {
  world::Rng root(seed);
  uncertainty = world::derive_stream(root);
  environment = world::derive_stream(root);
  sensors = world::derive_stream(root);
}

model::VehicleParams plant_parameters(const scenario::Scenario& s,
                                      std::vector<world::AppliedPerturbation>* applied) {
  if (applied) applied->clear();
  if (!s.uncertainty.present) return s.vehicle.params;
  RunStreams streams(s.seed);
  if (s.vehicle.buildup) {
    // The draw is the build-up parameters' (plant_buildup_parameters); the stand-in stays nominal.
    (void)world::perturb(*s.vehicle.buildup, s.uncertainty.spec, streams.uncertainty, applied);
    return s.vehicle.params;
  }
  return world::perturb(s.uncertainty.plant_nominal, s.uncertainty.spec, streams.uncertainty, applied);
}

std::optional<model::ComponentBuildupParams> plant_buildup_parameters(
    const scenario::Scenario& s, std::vector<world::AppliedPerturbation>* applied) {
  if (applied) applied->clear();
  if (!s.vehicle.buildup) return std::nullopt;
  if (!s.uncertainty.present) return s.vehicle.buildup;
  RunStreams streams(s.seed);
  return world::perturb(*s.vehicle.buildup, s.uncertainty.spec, streams.uncertainty, applied);
}

Surroundings::Surroundings(const scenario::Scenario& s, const model::VehicleParams& plant)
    : steps_per_wave_update_(s.environment.physics_steps_per_wave_update), step_(s.physics.step) {
  if (steps_per_wave_update_ < 1)
    throw std::invalid_argument("Surroundings: physics_steps_per_wave_update must be >= 1");
  RunStreams streams(s.seed);
  if (!s.environment.still_water())
    environment_ = std::make_unique<world::Environment>(s.environment.params, plant, streams.environment);
  if (s.sensors.sensors) {
    sensors_ = std::make_unique<world::SensorSuite>(*s.sensors.sensors, streams.sensors);
    estimator_ = std::make_unique<world::StateEstimator>(s.sensors.estimator);
    for (const char* name : {"measured.z[m]", "measured.z_dot[m/s]", "measured.theta[rad]",
                             "measured.q[rad/s]", "measured.u[m/s]"})
      signal_names_.emplace_back(name);
  }
  if (environment_ && environment_->current()) {
    signal_names_.emplace_back("current.speed[m/s]");
    signal_names_.emplace_back("current.direction[rad]");
  }
  if (environment_ && environment_->has_waves()) {
    signal_names_.emplace_back("wave.elevation[m]");
    signal_names_.emplace_back("wave.heave_force[N]");
    signal_names_.emplace_back("wave.pitch_moment[N m]");
  }
}

Surroundings::~Surroundings() = default;

void Surroundings::reset() {
  if (environment_) environment_->reset();
  if (sensors_) sensors_->reset();
  if (estimator_) estimator_->reset();
  waves_start_ = waves_end_ = waves_now_ = world::WaveLoads{};
  measured_ = control::Measurement{};
  cg_ = model::Vec3::Zero();
  flow_t_ = 0.0;
}

model::Flow Surroundings::flow(std::int64_t physics_tick, double t, const model::RigidState& state) {
  if (!environment_) return {};
  cg_ = state.eta.head<3>();
  flow_t_ = t;
  model::Flow f = environment_->current_flow(state.eta);
  if (environment_->has_waves()) {
    // A first-order hold: both ends of the interval for the pose at its start, so the loads do not
    // lag by half an interval as a plain hold would (0.1 s at 5 Hz: 5 degrees of a 7.5 s wave). The
    // hull moves a few decimetres over an interval, a few hundredths of a wavelength.
    const std::int64_t n = steps_per_wave_update_;
    const std::int64_t k = physics_tick % n;
    if (k == 0) {
      waves_start_ = environment_->wave_loads(state.eta, t);
      if (n > 1) waves_end_ = environment_->wave_loads(state.eta, t + static_cast<double>(n) * step_);
    }
    if (k == 0) {
      waves_now_ = waves_start_;
    } else {
      const double a = static_cast<double>(k) / static_cast<double>(n);
      waves_now_.wrench_body =
          waves_start_.wrench_body + a * (waves_end_.wrench_body - waves_start_.wrench_body);
      waves_now_.velocity_ned =
          waves_start_.velocity_ned + a * (waves_end_.velocity_ned - waves_start_.velocity_ned);
      waves_now_.rotation_body =
          waves_start_.rotation_body + a * (waves_end_.rotation_body - waves_start_.rotation_body);
    }
    f = world::Environment::with_waves(f, waves_now_);
  }
  // The current of the next step: the Gauss-Markov processes move on by one physics step.
  environment_->advance(step_);
  return f;
}

const control::Measurement* Surroundings::measure(double t, const model::RigidState& state,
                                                  const model::Vec6& nu_dot, double dt) {
  const bool current = environment_ && environment_->current();
  if (!sensors_ && !current) return nullptr;  // the true state, as the command source builds it
  const model::Vec6& eta = state.eta;
  // Speed through the water (see env::TrueMotion): the current only, not the wave orbital motion,
  // which a speed log averages out.
  const model::Vec3 current_body = current
                                       ? model::Vec3(model::rotation_zyx(eta(3), eta(4), eta(5)).transpose() *
                                                     environment_->current_flow(eta).current_ned)
                                       : model::Vec3::Zero();
  if (sensors_) {
    const world::SensorReadings readings = sensors_->read(world::TrueMotion{t, state, nu_dot, current_body});
    measured_ = estimator_->update(readings, dt);
    return &measured_;
  }
  const model::Vec6& nu = state.nu;
  control::Measurement& m = measured_;
  m.t = t;
  m.x = eta(0), m.y = eta(1), m.z = eta(2);
  m.phi = eta(3), m.theta = eta(4), m.psi = eta(5);
  m.u = nu(0) - current_body.x(), m.v = nu(1) - current_body.y(), m.w = nu(2) - current_body.z();
  m.p = nu(3), m.q = nu(4), m.r = nu(5);
  m.z_dot = model::eta_dot(eta, nu)(2);  // over ground: what the depth sensor sees change
  return &measured_;
}

void Surroundings::signal_values(std::span<double> out) const {
  if (out.size() != signal_names_.size())
    throw std::invalid_argument("Surroundings::signal_values: wrong span size");
  std::size_t i = 0;
  if (sensors_) {
    out[i++] = measured_.z;
    out[i++] = measured_.z_dot;
    out[i++] = measured_.theta;
    out[i++] = measured_.q;
    out[i++] = measured_.u;
  }
  if (environment_ && environment_->current()) {
    out[i++] = environment_->current()->speed();
    out[i++] = environment_->current()->direction();
  }
  if (environment_ && environment_->has_waves()) {
    out[i++] = environment_->surface_elevation(cg_.x(), cg_.y(), flow_t_);
    out[i++] = waves_now_.wrench_body(2);
    out[i++] = waves_now_.wrench_body(4);
  }
}

}  // namespace divesim::sim
