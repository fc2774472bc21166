#include "sim/closed_loop_source.hpp"

#include <algorithm>
#include <cmath>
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
  return {{"M_uw", h.M_uw}, {"M_uq", h.M_uq},
          {"M_qq", h.M_qq}, {"BG_B", v.r_G.z() * v.weight() - v.r_B.z() * v.buoyancy()},
          {"M_ds", h.M_ds}, {"J_pitch", v.inertia.y() - h.M_qdot},
          {"X_uu", h.X_uu}};
}

namespace {

// Pitch moment and surge force of the build-up model in level flight: every wrench but restoring.
model::Vec6 level_wrench(const model::ComponentBuildup& m, const model::Vec6& nu,
                         const model::ActuatorState& act) {
  const model::WrenchBreakdown w = m.wrenches(model::Vec6::Zero(), nu, act, model::Flow{});
  return w.total() - w.restoring;
}

model::Vec6 surge(double u) {
  model::Vec6 nu = model::Vec6::Zero();
  nu(0) = u;
  return nu;
}

}  // namespace

std::map<std::string, double> nominal_model_parameters(const model::ComponentBuildup& m, double u) {
  const auto& p = m.params();
  u = std::max(std::abs(u), 0.1);  // the derivatives are per u; a vehicle at rest is linearised at 0.1 m/s
  const model::ActuatorState idle{};
  const auto pitch = [&](const model::Vec6& nu, const model::ActuatorState& act) {
    return level_wrench(m, nu, act)(4);
  };
  const double hw = 1e-4, hq = 1e-4, hd = 1e-4;
  model::Vec6 w1 = surge(u), w2 = surge(u), q1 = surge(u), q2 = surge(u);
  w1(2) += hw, w2(2) -= hw, q1(4) += hq, q2(4) -= hq;
  const double dM_dw = (pitch(w1, idle) - pitch(w2, idle)) / (2 * hw);
  const double dM_dq = (pitch(q1, idle) - pitch(q2, idle)) / (2 * hq);
  model::ActuatorState s1{}, s2{};
  s1.stern = hd, s2.stern = -hd;
  const double dM_dds = (pitch(surge(u), s1) - pitch(surge(u), s2)) / (2 * hd);
  // The quadratic part: what is left at q = 0.2 rad/s beyond the linear term,
  // M(q) - M(0) - dM/dq q = M_qq q|q| (cross-flow drag of the hull strips).
  const double q_big = 0.2;
  model::Vec6 qb = surge(u);
  qb(4) = q_big;
  const double M_qq =
      std::min(0.0, (pitch(qb, idle) - pitch(surge(u), idle) - dM_dq * q_big) / (q_big * q_big));
  const double weight = m.weight();
  const double X_hull = level_wrench(m, surge(u), idle)(0);
  return {{"M_uw", dM_dw / u},
          {"M_uq", std::min(0.0, dM_dq / u)},
          {"M_qq", M_qq},
          {"BG_B", p.r_G.z() * weight - p.r_B.z() * m.buoyancy()},
          {"M_ds", dM_dds / (u * u)},
          {"J_pitch", m.mass_matrix()(4, 4)},
          {"X_uu", std::min(0.0, X_hull / (u * u))}};
}

double steady_rpm(const model::ComponentBuildup& m, double u) {
  const auto surge_force = [&](double rpm) {
    model::ActuatorState act{};
    act.propeller_rpm = rpm;
    return level_wrench(m, surge(u), act)(0);
  };
  double lo = 0.0, hi = m.params().propeller.max_rpm;
  if (surge_force(hi) <= 0.0) return hi;
  if (surge_force(lo) >= 0.0) return lo;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (surge_force(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

std::map<std::string, double> controller_parameters(const scenario::ControlConfig& config,
                                                    const model::VehicleParams& vehicle) {
  return controller_parameters(config, nominal_model_parameters(vehicle));
}

std::map<std::string, double> controller_parameters(const scenario::ControlConfig& config,
                                                    const std::map<std::string, double>& model) {
  std::map<std::string, double> params = config.params;
  if (!config.model_from_vehicle) return params;
  const auto probe =
      control::create_controller(config.controller, {}, control::ControllerFiles{config.rule_base});
  for (const auto& info : probe->parameters()) {
    const auto it = model.find(last_part(info.name));
    if (it != model.end() && !params.contains(info.name)) params[info.name] = it->second;
  }
  return params;
}

ClosedLoopSource::ClosedLoopSource(const scenario::Scenario& scenario)
    : ClosedLoopSource(scenario, role_of(scenario.control.value().controller),
                       [&scenario](const std::map<std::string, double>& model) {
                         const scenario::ControlConfig& c = *scenario.control;
                         return control::create_controller(c.controller, controller_parameters(c, model),
                                                           control::ControllerFiles{c.rule_base});
                       }) {}

namespace {

// An injected controller gets what controller_parameters gives a registered one, for the parameters
// it declares: the written value, else (with model_from_vehicle) the vehicle's nominal-model value.
void set_declared_parameters(control::Controller& made, const scenario::ControlConfig& config,
                             const std::map<std::string, double>& model) {
  for (const auto& info : made.parameters()) {
    if (const auto it = config.params.find(info.name); it != config.params.end()) {
      made.set(info.name, it->second);
    } else if (config.model_from_vehicle) {
      if (const auto m = model.find(last_part(info.name)); m != model.end()) made.set(info.name, m->second);
    }
  }
}

}  // namespace

ClosedLoopSource::ClosedLoopSource(const scenario::Scenario& scenario, control::ControllerPtr controller,
                                   control::ControllerRole role)
    : ClosedLoopSource(scenario, role, [&](const std::map<std::string, double>& model) {
        if (!controller) throw std::invalid_argument("ClosedLoopSource: no controller");
        set_declared_parameters(*controller, *scenario.control, model);
        return std::move(controller);
      }) {}

ClosedLoopSource::ClosedLoopSource(const scenario::Scenario& scenario, control::ControllerRole role,
                                   const ControllerMaker& make)
    : role_(role),
      reference_(scenario.reference, scenario.initial.state),
      rudder_(rudder_only(scenario.schedule)),
      ticks_per_update_(scenario.control->control_ticks_per_update) {
  const scenario::ControlConfig& c = *scenario.control;
  propeller_ = scenario.vehicle.has_propeller();
  if (scenario.vehicle.buildup) {
    const model::ComponentBuildup vehicle(*scenario.vehicle.buildup);
    const double u = scenario.reference.speed.value_or(scenario.initial.state.nu[0]);
    controller_ = make(nominal_model_parameters(vehicle, u));
    rpm_hold_.set("rpm_max", c.speed_hold.contains("rpm_max") ? c.speed_hold.at("rpm_max")
                                                              : scenario.actuators.limits.propeller.max_rpm);
    if (c.model_from_vehicle && !c.speed_hold.contains("rpm_per_speed") && std::abs(u) > 0.0)
      rpm_hold_.set("rpm_per_speed", steady_rpm(vehicle, u) / std::abs(u));
    for (const auto& [name, value] : c.speed_hold)
      if (name != "rpm_max") rpm_hold_.set(name, value);
    controller_signals_ = controller_->signals().size();
    speed_signals_ = rpm_hold_.signals().size();
    reset();
    return;
  }
  controller_ = make(nominal_model_parameters(scenario.vehicle.params));
  // The thrust limits are the actuator's unless the scenario narrows them; max first, so that a
  // minimum above the default maximum is accepted.
  const auto& thrust = scenario.actuators.limits.thrust;
  speed_hold_.set("thrust_max",
                  c.speed_hold.contains("thrust_max") ? c.speed_hold.at("thrust_max") : thrust.max);
  speed_hold_.set("thrust_min",
                  c.speed_hold.contains("thrust_min") ? c.speed_hold.at("thrust_min") : thrust.min);
  if (c.model_from_vehicle && !c.speed_hold.contains("X_uu"))
    speed_hold_.set("X_uu", scenario.vehicle.params.hydro.X_uu);
  for (const auto& [name, value] : c.speed_hold)
    if (name != "thrust_min" && name != "thrust_max") speed_hold_.set(name, value);
  controller_signals_ = controller_->signals().size();
  speed_signals_ = speed_hold_.signals().size();
  reset();
}

void ClosedLoopSource::reset() {
  controller_->reset();
  speed_hold_.reset();
  rpm_hold_.reset();
  held_ = Command{};
}

Command ClosedLoopSource::update(const ControlInput& in) {
  if (in.tick % ticks_per_update_ == 0) {
    const double dt = in.dt * static_cast<double>(ticks_per_update_);
    const control::Measurement m = in.measured ? *in.measured : measure(in.state, in.t);
    const control::Reference ref = reference_.at(in.t);
    const control::Output out = controller_->update(m, ref, in.feedback, dt);
    held_.actuators.stern = out.stern;
    if (propeller_) {
      held_.actuators.propeller_rpm = rpm_hold_.update(ref.u, m.u, dt);
    } else {
      held_.actuators.thrust = speed_hold_.update(ref.u, m.u, dt);
    }
    held_.pitch_cmd = out.theta_cmd;
    held_.depth_ref =
        role_ == control::ControllerRole::Pitch ? std::numeric_limits<double>::quiet_NaN() : ref.z;
    held_.speed_ref = ref.u;
  }
  held_.actuators.rudder = rudder_.at_tick(in.tick).actuators.rudder;
  return held_;
}

void describe_controller(const control::Controller& c, telemetry::Telemetry& t) {
  t.explaining_signals.clear();
  t.flags.clear();
  t.gain_units.clear();
  for (const auto& s : c.signals()) {
    if (s.explains) t.explaining_signals.push_back(s.name + "[" + s.unit + "]");
    if (s.flag) t.flags.push_back(s.name);
  }
  for (const auto& p : c.parameters()) {
    t.gain_units[p.name] = p.unit;
    if (p.kind == control::ParamKind::Flag) t.flags.push_back(p.name);
  }
}

bool describe_registered_controller(telemetry::Telemetry& t) {
  const auto registered = control::registered_controllers();
  if (std::none_of(registered.begin(), registered.end(),
                   [&](const auto& d) { return d.name == t.controller; }))
    return false;
  describe_controller(*control::create_controller(t.controller), t);
  return true;
}

std::vector<std::string> ClosedLoopSource::signal_names() const {
  std::vector<std::string> names;
  for (const auto& s : controller_->signals()) names.push_back(s.name + "[" + s.unit + "]");
  for (const auto& s : propeller_ ? rpm_hold_.signals() : speed_hold_.signals())
    names.push_back("speed_hold." + s.name + "[" + s.unit + "]");
  return names;
}

void ClosedLoopSource::signal_values(std::span<double> out) const {
  if (out.size() != controller_signals_ + speed_signals_)
    throw std::invalid_argument("ClosedLoopSource::signal_values: wrong span size");
  controller_->signal_values(out.first(controller_signals_));
  if (propeller_) {
    rpm_hold_.signal_values(out.subspan(controller_signals_));
  } else {
    speed_hold_.signal_values(out.subspan(controller_signals_));
  }
}

std::map<std::string, double> ClosedLoopSource::gains() const {
  std::map<std::string, double> g;
  for (const auto& p : controller_->parameters()) g[p.name] = controller_->get(p.name);
  if (propeller_) {
    for (const auto& p : rpm_hold_.parameters()) g["speed_hold." + p.name] = rpm_hold_.get(p.name);
  } else {
    for (const auto& p : speed_hold_.parameters()) g["speed_hold." + p.name] = speed_hold_.get(p.name);
  }
  return g;
}

SpeedHoldView ClosedLoopSource::speed_hold_view() const {
  SpeedHoldView v;
  v.rpm = propeller_;
  const auto fill = [&v](const auto& hold) {
    v.parameters = hold.parameters();
    for (const auto& p : v.parameters) v.values.push_back(hold.get(p.name));
    v.signals = hold.signals();
    v.signal_values.resize(v.signals.size());
    hold.signal_values(v.signal_values);
  };
  if (propeller_) {
    fill(rpm_hold_);
  } else {
    fill(speed_hold_);
  }
  return v;
}

}  // namespace divesim::sim
