// Test-only closed loop: the linearised INFANTE dive plane (model::linearize_dive_plane of the real
// model, x = [w, q, theta, z]) behind the real stern-plane actuator, stepped with RK4. It lets the
// controllers be tested on their own while the full 6-DOF simulation is tested elsewhere.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "common/paths.hpp"
#include "control/actuator.hpp"
#include "control/controller.hpp"
#include "model/hydrodynamics.hpp"
#include "model/linearization.hpp"
#include "model/vehicle_params.hpp"
#include "scenario/vehicle_file.hpp"

namespace divesim::testing {

inline model::VehicleParams infante(const std::string& linear_set = "B", double delta_weight = 0.0) {
  scenario::VehicleOverrides overrides;
  overrides.linear_set = linear_set;
  overrides.delta_weight = delta_weight;
  return scenario::load_vehicle(common::data_path("assets/vehicles/infante.toml"), overrides);
}

class DivePlaneRig {
 public:
  // Linearised at speed U. Whatever the model gives at level trim (w = q = theta = 0, u = U, fins
  // at zero) - a heave force from W - B, a trim moment from a CG offset - enters as a constant
  // acceleration, computed from the model rather than retyped.
  DivePlaneRig(const model::VehicleParams& vehicle, double speed, double initial_depth = 0.0)
      : speed_(speed), depth0_(initial_depth) {
    const model::Hydrodynamics hydro(vehicle);
    lin_ = model::linearize_dive_plane(hydro, speed);
    model::Vec6 nu = model::Vec6::Zero();
    nu(0) = speed;
    const model::Vec6 trim = hydro.acceleration(model::Vec6::Zero(), nu, {}, {});
    bias_ = Eigen::Vector4d(trim(2), trim(4), 0.0, 0.0);
  }

  const model::DivePlaneLinear& linear() const { return lin_; }
  const control::FinActuator& stern() const { return stern_; }
  double speed() const { return speed_; }
  double depth() const { return depth0_ + x_(3); }
  double pitch() const { return x_(2); }
  double time() const { return t_; }

  control::Measurement measure() const {
    control::Measurement m;
    m.t = t_;
    m.u = speed_;
    m.w = x_(0);
    m.q = x_(1);
    m.theta = x_(2);
    m.z = depth();
    m.z_dot = x_(0) - speed_ * x_(2);
    return m;
  }
  control::ActuatorFeedback feedback() const { return {stern_.saturated(), stern_.angle()}; }

  // Holds the command over dt: actuator first (exact), then RK4 of the linear plant.
  void advance(double stern_command, double dt) {
    const double delta = stern_.step(stern_command, dt);
    const auto f = [&](const Eigen::Vector4d& x) {
      return Eigen::Vector4d(lin_.A * x + lin_.B * delta + bias_);
    };
    const Eigen::Vector4d k1 = f(x_), k2 = f(x_ + 0.5 * dt * k1), k3 = f(x_ + 0.5 * dt * k2),
                          k4 = f(x_ + dt * k3);
    x_ += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    t_ += dt;
  }

 private:
  model::DivePlaneLinear lin_;
  double speed_, depth0_;
  Eigen::Vector4d bias_;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  control::FinActuator stern_;
  double t_ = 0.0;
};

struct Trace {
  std::vector<double> t, z, theta, stern, stern_cmd, theta_cmd;
  std::vector<bool> saturated;
  std::vector<std::vector<double>> signals;
};

// Runs the controller in the loop for `duration` seconds at control period dt.
inline Trace run_closed_loop(control::Controller& c, DivePlaneRig& rig,
                             const std::function<control::Reference(double)>& reference, double duration,
                             double dt = 0.02) {
  Trace tr;
  std::vector<double> sig(c.signals().size());
  const auto ticks = static_cast<long>(duration / dt + 0.5);
  for (long k = 0; k < ticks; ++k) {
    const control::Measurement m = rig.measure();
    const control::Output out = c.update(m, reference(m.t), rig.feedback(), dt);
    c.signal_values(sig);
    tr.t.push_back(m.t);
    tr.z.push_back(m.z);
    tr.theta.push_back(m.theta);
    tr.stern.push_back(rig.stern().angle());
    tr.stern_cmd.push_back(out.stern);
    tr.theta_cmd.push_back(out.theta_cmd);
    tr.saturated.push_back(rig.stern().saturated());
    tr.signals.push_back(sig);
    rig.advance(out.stern, dt);
  }
  return tr;
}

inline std::size_t signal_index(const control::Controller& c, const std::string& name) {
  const auto infos = c.signals();
  for (std::size_t i = 0; i < infos.size(); ++i)
    if (infos[i].name == name) return i;
  throw std::invalid_argument("no signal " + name);
}

constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace divesim::testing
