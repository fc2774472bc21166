#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "common/number_format.hpp"
#include "model/buildup_forces.hpp"
#include "model/component_buildup.hpp"
#include "model/hydrodynamics.hpp"
#include "physics/plant_diverged.hpp"
#include "physics/plant_factory.hpp"

namespace divesim::sim {
namespace {

physics::PlantOptions plant_options(const scenario::Scenario& s) {
  const scenario::PhysicsConfig& p = s.physics;
  physics::PlantOptions o;
  o.seabed = p.seabed;
  o.seabed_depth = p.seabed_depth;
  // The contact box of a torpedo-shaped hull: its length and diameter.
  if (s.vehicle.buildup)
    o.hull_extents =
        model::Vec3(s.vehicle.buildup->length, s.vehicle.buildup->diameter, s.vehicle.buildup->diameter);
  return o;
}

std::shared_ptr<const model::VehicleModel> make_vehicle_model(const scenario::Scenario& s,
                                                              const model::VehicleParams& plant) {
  if (const auto buildup = plant_buildup_parameters(s))
    return std::make_shared<const model::ComponentBuildup>(*buildup);
  return std::make_shared<const model::Hydrodynamics>(plant);
}

bool finite(const model::RigidState& s) {
  return s.eta.allFinite() && s.nu.allFinite();
}

// Far beyond anything INFANTE can do (top speed about 2.5 m/s; a scenario may start at up to 10 m/s
// and 360 deg/s): a state past them is a numerical divergence, stopped before it grows into NaN.
constexpr double kMaxSpeed = 30.0;  // |(u, v, w)| [m/s]
constexpr double kMaxRate = 10.0;   // |(p, q, r)| [rad/s]
constexpr const char* kLikelyCause =
    "likely cause: an unstable controller (gains, signs) or a physics step too coarse for the dynamics";

// Why the state cannot go on (empty if it can): divergence, or leaving the water the model holds in.
std::string out_of_bounds(const model::RigidState& s, const scenario::PhysicsConfig& p) {
  const double speed = s.nu.head<3>().norm(), rate = s.nu.tail<3>().norm();
  if (speed > kMaxSpeed) {
    return "diverged: speed |(u, v, w)| = " + common::format_number(speed) + " m/s is beyond " +
           common::format_number(kMaxSpeed) + " m/s; " + kLikelyCause;
  }
  if (rate > kMaxRate) {
    return "diverged: angular rate |(p, q, r)| = " + common::format_number(rate) + " rad/s is beyond " +
           common::format_number(kMaxRate) + " rad/s; " + kLikelyCause;
  }
  // The model is a fully submerged hull (no wave-making, no loss of buoyancy): above the surface it
  // would fly on, so the run stops where it surfaced.
  if (s.eta[2] < 0) {
    return "surfaced: the centre of gravity rose above the water surface (z = " +
           common::format_number(s.eta[2]) + " m); the model holds only for a submerged hull";
  }
  // Only the Bullet plant has seabed contacts; the others would sink through the floor.
  if (p.seabed && p.plant != "bullet" && s.eta[2] >= p.seabed_depth) {
    return "grounded: reached the seabed at z = " + common::format_number(s.eta[2]) +
           " m (physics.seabed_depth_m = " + common::format_number(p.seabed_depth) + " m); the " + p.plant +
           " plant has no contact model (plant = \"bullet\" has)";
  }
  return {};
}

std::string describe(const model::Vec6& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) text += ", ";
    text += common::format_number(v[i]);
  }
  text += "]";
  return text;
}

}  // namespace

Simulation::Simulation(const scenario::Scenario& scenario)
    : Simulation(scenario, make_command_source(scenario)) {}

Simulation::Simulation(const scenario::Scenario& scenario, std::unique_ptr<CommandSource> source)
    : scenario_(scenario),
      plant_params_(sim::plant_parameters(scenario)),
      vehicle_model_(make_vehicle_model(scenario, plant_params_)),
      plant_(physics::make_plant(scenario.physics.plant, vehicle_model_, plant_options(scenario))),
      actuators_(scenario.actuators.limits),
      source_(std::move(source)),
      surroundings_(std::make_unique<Surroundings>(scenario, plant_params_)) {
  if (!source_) throw std::invalid_argument("Simulation: no command source");
  reset();
}

Simulation::~Simulation() = default;

double Simulation::time() const {
  return static_cast<double>(physics_tick_) * scenario_.physics.step;
}

void Simulation::reset() {
  physics_tick_ = 0;
  control_tick_ = 0;
  status_ = RunStatus::Running;
  state_ = scenario_.initial.state;
  plant_->reset(state_);
  source_->reset();
  surroundings_->reset();

  telemetry_ = telemetry::Telemetry{};
  telemetry_.scenario = scenario_.name;
  telemetry_.controller = source_->name();
  telemetry_.gains = source_->gains();
  telemetry_.signal_names = source_->signal_names();
  telemetry_.propeller = scenario_.vehicle.has_propeller();
  source_->describe(telemetry_);
  for (const std::string& name : surroundings_->signal_names()) telemetry_.signal_names.push_back(name);
  telemetry_.samples.reserve(
      static_cast<std::size_t>(scenario_.control_ticks / scenario_.physics.control_ticks_per_output + 1));

  issue_command();
  // Thrust has no dynamics of its own: it is in force from t = 0, so the first sample shows it.
  // The fins start at rest and move at their rate limit.
  // A propeller in rpm starts at [actuators.propeller] initial_rpm, else at its first command.
  actuators_.reset({0.0, 0.0, command_.actuators.thrust,
                    scenario_.actuators.initial_rpm.value_or(command_.actuators.propeller_rpm)});
  update_sample();
  record();
}

void Simulation::issue_command() {
  ControlInput in;
  in.tick = control_tick_;
  in.t = time();
  in.dt = scenario_.control_period();
  in.state = state_;
  in.feedback = actuators_.feedback();
  in.measured = surroundings_->measure(in.t, state_, plant_->last_acceleration(), in.dt);
  command_ = source_->update(in);
}

void Simulation::update_sample() {
  const model::Vec6& eta = state_.eta;
  const model::Vec6& nu = state_.nu;
  telemetry::Sample& s = current_;
  s.t = time();
  s.x = eta[0], s.y = eta[1], s.z = eta[2];
  s.roll = eta[3], s.pitch = eta[4], s.yaw = eta[5];
  s.u = nu[0], s.v = nu[1], s.w = nu[2], s.p = nu[3], s.q = nu[4], s.r = nu[5];
  s.stern_cmd = command_.actuators.stern;
  s.rudder_cmd = command_.actuators.rudder;
  s.thrust_cmd = command_.actuators.thrust;
  const model::ActuatorState applied = actuators_.state();
  s.stern = applied.stern;
  s.rudder = applied.rudder;
  s.thrust = applied.thrust;
  s.depth_ref = command_.depth_ref;
  s.pitch_cmd = command_.pitch_cmd;
  s.speed_ref = command_.speed_ref;
  if (scenario_.vehicle.buildup) {
    // Thrust the hull feels at the commanded and the applied shaft speed, at the speed of this sample.
    const auto& b = *scenario_.vehicle.buildup;
    const double speed = nu.head<3>().norm();
    s.propeller_rpm_cmd = command_.actuators.propeller_rpm;
    s.propeller_rpm = applied.propeller_rpm;
    s.thrust_cmd = model::propeller_wrench(b.propeller, b.rho, s.propeller_rpm_cmd, speed)(0);
    s.thrust = model::propeller_wrench(b.propeller, b.rho, s.propeller_rpm, speed)(0);
  }
  s.signals.resize(telemetry_.signal_names.size());
  const std::size_t own = s.signals.size() - surroundings_->signal_names().size();
  source_->signal_values(std::span<double>(s.signals).first(own));
  surroundings_->signal_values(std::span<double>(s.signals).subspan(own));
}

void Simulation::record() {
  telemetry_.samples.push_back(current_);
}

void Simulation::fail(const std::string& why) {
  status_ = RunStatus::Failed;
  telemetry_.complete = false;
  telemetry_.stop_reason = why;
}

bool Simulation::step_physics() {
  const double dt = scenario_.physics.step;
  // The actuators reach their end-of-tick position first, so a new command acts without a tick of delay.
  const model::ActuatorState applied = actuators_.step(command_.actuators, dt);
  const model::Flow flow = flow_ ? flow_(time(), state_) : surroundings_->flow(physics_tick_, time(), state_);
  const double t_next = static_cast<double>(physics_tick_ + 1) * dt;
  try {
    plant_->step(applied, flow, dt);
  } catch (const physics::PlantDiverged& e) {
    fail("non-finite state at t = " + common::format_number(t_next) + " s (physics tick " +
         std::to_string(physics_tick_ + 1) + "): " + e.what() + "; last finite eta = " +
         describe(state_.eta) + ", nu = " + describe(state_.nu) + "; " + kLikelyCause);
    return false;
  }
  const model::RigidState next = plant_->state();
  if (!finite(next)) {
    fail("non-finite state at t = " + common::format_number(t_next) + " s (physics tick " +
         std::to_string(physics_tick_ + 1) + "): eta = " + describe(next.eta) +
         ", nu = " + describe(next.nu) + "; last finite eta = " + describe(state_.eta) +
         ", nu = " + describe(state_.nu) + "; " + kLikelyCause);
    return false;
  }
  if (const std::string why = out_of_bounds(next, scenario_.physics); !why.empty()) {
    fail(why + " at t = " + common::format_number(t_next) + " s (physics tick " +
         std::to_string(physics_tick_ + 1) + "): eta = " + describe(next.eta) +
         ", nu = " + describe(next.nu));
    return false;
  }
  state_ = next;
  ++physics_tick_;
  return true;
}

RunStatus Simulation::advance() {
  if (status_ != RunStatus::Running) return status_;
  for (std::int64_t i = 0; i < scenario_.physics.physics_steps_per_control; ++i) {
    if (!step_physics()) return status_;
  }
  ++control_tick_;
  issue_command();
  update_sample();
  if (control_tick_ % scenario_.physics.control_ticks_per_output == 0) record();
  if (control_tick_ >= scenario_.control_ticks) status_ = RunStatus::Finished;
  return status_;
}

RunStatus Simulation::run(const RunCallbacks& callbacks) {
  const std::int64_t total = scenario_.control_ticks;
  const std::int64_t every = std::max<std::int64_t>(1, total / 100);
  while (status_ == RunStatus::Running) {
    advance();
    if (callbacks.progress && (control_tick_ % every == 0 || status_ != RunStatus::Running)) {
      callbacks.progress({control_tick_, total, time(), scenario_.duration});
    }
    if (status_ == RunStatus::Running && callbacks.stop && callbacks.stop()) break;
  }
  return status_;
}

}  // namespace divesim::sim
