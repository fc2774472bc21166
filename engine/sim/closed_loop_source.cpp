#include "sim/closed_loop_source.hpp"

#include <limits>
#include <stdexcept>

#include "model/kinematics.hpp"

namespace divesim::sim {
namespace {

std::string last_part(const std::string& name) {
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

control::ControllerRole role_of(const std::string& name) {
  for (const auto& d : control::registered_controllers())
    if (d.name == name) return d.role;
  throw std::invalid_argument("unknown controller '" + name + "'");
}

control::Measurement measure(const model::RigidState& s, double t) {
  control::Measurement m;
  m.t = t;
  const model::Vec6& eta = s.eta;
  const model::Vec6& nu = s.nu;
  m.x = eta[0], m.y = eta[1], m.z = eta[2];
  m.phi = eta[3], m.theta = eta[4], m.psi = eta[5];
  m.u = nu[0], m.v = nu[1], m.w = nu[2];
  m.p = nu[3], m.q = nu[4], m.r = nu[5];
  m.z_dot = model::eta_dot(eta, nu)[2];
  return m;
}

std::vector<scenario::ScheduleEntry> rudder_only(std::vector<scenario::ScheduleEntry> schedule) {
  for (auto& e : schedule) e.stern.reset(), e.thrust.reset();
  return schedule;
}

}  // namespace

std::map<std::string, double> nominal_model_parameters(const model::VehicleParams& v) {
  const auto& h = v.hydro;
  return {{"M_uw", h.M_uw},
          {"M_uq", h.M_uq},
          {"M_qq", h.M_qq},
          {"BG_B", v.r_G.z() * v.weight() - v.r_B.z() * v.buoyancy()},
          {"M_ds", h.M_ds},
          {"J_pitch", v.inertia.y() - h.M_qdot},
          {"X_uu", h.X_uu}};
}

std::map<std::string, double> controller_parameters(const scenario::ControlConfig& config, const model::VehicleParams& vehicle) {
  std::map<std::string, double> params = config.params;
  if (!config.model_from_vehicle) return params;
  const auto model = nominal_model_parameters(vehicle);
  const auto probe = control::create_controller(config.controller, {},
                                                control::ControllerFiles{config.rule_base});
  for (const auto& info : probe->parameters()) {
    const auto it = model.find(last_part(info.name));
    if (it != model.end() && !params.contains(info.name)) params[info.name] = it->second;
  }
  return params;
}

ClosedLoopSource::ClosedLoopSource(const scenario::Scenario& scenario)
    : role_(role_of(scenario.control.value().controller)),
      reference_(scenario.reference, scenario.initial.state),
      rudder_(rudder_only(scenario.schedule)),
      ticks_per_update_(scenario.control->control_ticks_per_update) {
  const scenario::ControlConfig& c = *scenario.control;
  controller_ = control::create_controller(c.controller, controller_parameters(c, scenario.vehicle.params),
                                           control::ControllerFiles{c.rule_base});
  // The thrust limits are the actuator's unless the scenario narrows them; max first, so that a
  // minimum above the default maximum is accepted.
  const auto& thrust = scenario.actuators.limits.thrust;
  speed_hold_.set("thrust_max", c.speed_hold.contains("thrust_max") ? c.speed_hold.at("thrust_max") : thrust.max);
  speed_hold_.set("thrust_min", c.speed_hold.contains("thrust_min") ? c.speed_hold.at("thrust_min") : thrust.min);
  if (c.model_from_vehicle && !c.speed_hold.contains("X_uu")) speed_hold_.set("X_uu", scenario.vehicle.params.hydro.X_uu);
  for (const auto& [name, value] : c.speed_hold)
    if (name != "thrust_min" && name != "thrust_max") speed_hold_.set(name, value);
  controller_signals_ = controller_->signals().size();
  speed_signals_ = speed_hold_.signals().size();
  reset();
}

void ClosedLoopSource::reset() {
  controller_->reset();
  speed_hold_.reset();
  held_ = Command{};
}

Command ClosedLoopSource::update(const ControlInput& in) {
  if (in.tick % ticks_per_update_ == 0) {
    const double dt = in.dt * static_cast<double>(ticks_per_update_);
    const control::Measurement m = in.measured ? *in.measured : measure(in.state, in.t);
    const control::Reference ref = reference_.at(in.t);
    const control::Output out = controller_->update(m, ref, in.feedback, dt);
    held_.actuators.stern = out.stern;
    held_.actuators.thrust = speed_hold_.update(ref.u, m.u, dt);
    held_.pitch_cmd = out.theta_cmd;
    held_.depth_ref = role_ == control::ControllerRole::Pitch ? std::numeric_limits<double>::quiet_NaN() : ref.z;
    held_.speed_ref = ref.u;
  }
  held_.actuators.rudder = rudder_.at_tick(in.tick).actuators.rudder;
  return held_;
}

std::vector<std::string> ClosedLoopSource::signal_names() const {
  std::vector<std::string> names;
  for (const auto& s : controller_->signals()) names.push_back(s.name + "[" + s.unit + "]");
  for (const auto& s : speed_hold_.signals()) names.push_back("speed_hold." + s.name + "[" + s.unit + "]");
  return names;
}

void ClosedLoopSource::signal_values(std::span<double> out) const {
  if (out.size() != controller_signals_ + speed_signals_)
    throw std::invalid_argument("ClosedLoopSource::signal_values: wrong span size");
  controller_->signal_values(out.first(controller_signals_));
  speed_hold_.signal_values(out.subspan(controller_signals_));
}

std::map<std::string, double> ClosedLoopSource::gains() const {
  std::map<std::string, double> g;
  for (const auto& p : controller_->parameters()) g[p.name] = controller_->get(p.name);
  for (const auto& p : speed_hold_.parameters()) g["speed_hold." + p.name] = speed_hold_.get(p.name);
  return g;
}

}  // namespace divesim::sim
