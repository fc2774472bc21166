// The two MSS REMUS 100 reference trajectories (tests/data/remus100/README.md) and the replay of
// their manoeuvres on a DiveSim plant: commands in DiveSim's signs, actuator lags, current, and
// the worst differences against the reference rows.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/kinematics.hpp"
#include "physics/plant.hpp"

namespace divesim::physics::testing {

struct ReferenceRow {
  double t = 0;
  model::RigidState state;  // SI units, radians
};

// Reads the first 13 columns (t, eta with angles in deg, nu with rates in deg/s); skips '#'
// comment lines and the header.
inline std::vector<ReferenceRow> load_reference(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::vector<ReferenceRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::stringstream fields(line);
    std::string cell;
    double v[13];
    for (double& x : v) {
      if (!std::getline(fields, cell, ',')) throw std::runtime_error("short row in " + path + ": " + line);
      x = std::stod(cell);
    }
    ReferenceRow r;
    r.t = v[0];
    r.state.eta << v[1], v[2], v[3], v[4] * kDeg, v[5] * kDeg, v[6] * kDeg;
    r.state.nu << v[7], v[8], v[9], v[10] * kDeg, v[11] * kDeg, v[12] * kDeg;
    rows.push_back(r);
  }
  return rows;
}

// A manoeuvre as the plant sees it: commands at t = k dt, optional first-order lags, the water.
struct Manoeuvre {
  model::RigidState initial;
  std::function<model::ActuatorState(double t)> command;
  double fin_lag = 0;        // time constant of rudder and stern plane [s]; 0: ideal actuators
  double propeller_lag = 0;  // time constant of the shaft speed [s]; 0: ideal
  // How the lags are discretised: exactly (x <- c + (x - c) e^(-dt/T)) or by forward Euler
  // (x <- x + dt (c - x)/T), as the MSS driver of ref1 does.
  bool euler_lags = false;
  model::Flow flow;
};

// One tick of the first-order lag x' = (c - x)/T with c held.
inline double lag_step(double x, double c, double tau, double dt, bool euler) {
  if (!(tau > 0.0)) return c;
  return euler ? x + dt * (c - x) / tau : c + (x - c) * std::exp(-dt / tau);
}

struct ReplayError {
  double position = 0;                                 // max |p - p_ref| [m]
  double attitude = 0;                                 // max rotation angle between the two attitudes [rad]
  double speed = 0;                                    // max |u - u_ref|, |v - v_ref|, |w - w_ref| [m/s]
  double t_position = 0, t_attitude = 0, t_speed = 0;  // when each maximum happened [s]
};

// Steps the plant at dt through the manoeuvre and compares with every reference row. The applied
// actuators start at the commanded value for ideal actuators and at zero through lags (as the
// reference driver does), and are held over each tick.
inline ReplayError replay(Plant& plant, const Manoeuvre& m, const std::vector<ReferenceRow>& ref, double dt) {
  if (ref.empty()) throw std::runtime_error("empty reference");
  plant.reset(m.initial);
  const double row_period = ref.size() > 1 ? ref[1].t - ref[0].t : dt;
  const long every = std::lround(row_period / dt);
  model::ActuatorState applied;
  if (m.fin_lag <= 0.0) applied = m.command(0.0);
  ReplayError e;
  auto compare = [&](const model::RigidState& s, const ReferenceRow& r) {
    const double dp = (s.eta.head<3>() - r.state.eta.head<3>()).norm();
    const Eigen::AngleAxisd rel(model::rotation_zyx(s.eta(3), s.eta(4), s.eta(5)).transpose() *
                                model::rotation_zyx(r.state.eta(3), r.state.eta(4), r.state.eta(5)));
    const double da = std::abs(rel.angle());
    const double dv = (s.nu.head<3>() - r.state.nu.head<3>()).cwiseAbs().maxCoeff();
    if (dp > e.position) {
      e.position = dp;
      e.t_position = r.t;
    }
    if (da > e.attitude) {
      e.attitude = da;
      e.t_attitude = r.t;
    }
    if (dv > e.speed) {
      e.speed = dv;
      e.t_speed = r.t;
    }
  };
  compare(plant.state(), ref[0]);
  const long ticks = static_cast<long>(ref.size() - 1) * every;
  for (long k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    const model::ActuatorState c = m.command(t);
    if (m.fin_lag <= 0.0) applied = c;
    plant.step(applied, m.flow, dt);
    if (m.fin_lag > 0.0) {
      applied.stern = lag_step(applied.stern, c.stern, m.fin_lag, dt, m.euler_lags);
      applied.rudder = lag_step(applied.rudder, c.rudder, m.fin_lag, dt, m.euler_lags);
      applied.propeller_rpm =
          lag_step(applied.propeller_rpm, c.propeller_rpm, m.propeller_lag, dt, m.euler_lags);
    }
    if ((k + 1) % every == 0) compare(plant.state(), ref[static_cast<std::size_t>((k + 1) / every)]);
  }
  return e;
}

}  // namespace divesim::physics::testing
