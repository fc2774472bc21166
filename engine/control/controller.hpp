// One small interface for every depth/pitch controller (design.md §4). Parameters and internal
// signals are listed and addressed by name so the GUI, sweeps and scenario files need no
// per-controller code. Cascades are compositions of two Controllers (control/cascade.hpp).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace divesim::control {

// What the controller is told about the vehicle (true state or sensor/estimator output).
struct Measurement {
  double t = 0;
  double x = 0, y = 0, z = 0;          // NED position [m]; z = depth
  double phi = 0, theta = 0, psi = 0;  // attitude [rad]
  double u = 0, v = 0, w = 0;          // body velocity [m/s]
  double p = 0, q = 0, r = 0;          // body rates [rad/s]
  double z_dot = 0;                    // depth rate [m/s]
};

// What it is asked to do. Depth references come with their derivatives (from a prefilter or the
// profile); theta is the pitch command when the controller is an inner (pitch) loop.
struct Reference {
  double z = 0, z_dot = 0, z_ddot = 0;  // [m, m/s, m/s^2]
  double theta = 0;                     // pitch command [rad]
  double u = 0;                         // surge-speed command [m/s]
};

// What it asks for. A pitch (inner) loop fills stern; a depth (outer) loop fills theta_cmd.
struct Output {
  double stern = 0;      // stern-plane command [rad]
  double theta_cmd = 0;  // pitch command for an inner loop [rad]
};

// What the actuators did with the last command, fed back for anti-windup and frozen adaptation.
struct ActuatorFeedback {
  bool stern_saturated = false;  // angle or rate limit active
  double stern_applied = 0;      // [rad]
};

enum class ParamKind {
  Real,     // any value in [min, max]
  Integer,  // a whole number in [min, max]
  Flag,     // 0 (off) or 1 (on)
};

struct ParamInfo {
  std::string name;                  // e.g. "gamma", "k_z"
  std::string unit;                  // e.g. "1/s", "rad/m", "-"
  std::string description;           // one line for --help and GUI tooltips
  double min = 0, max = 0;           // valid range (checked when set)
  ParamKind kind = ParamKind::Real;  // the GUI shows a flag as a checkbox, an integer as a whole-step slider
};

struct SignalInfo {
  std::string name;  // e.g. "theta_m", "vartheta1", "V"
  std::string unit;
  std::string description;
  // Declared by the controller next to its signals (SignalTable::explain, ::flag): the few signals
  // that explain what it does, plotted on the run's one or two pages of controller signals
  // (render/plots.hpp); and 0/1 internal flags, which the video's HUD leaves out.
  bool explains = false;
  bool flag = false;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string_view name() const = 0;  // registry name, e.g. "mrac_mit"
  virtual void reset() = 0;                   // back to the configured initial state
  virtual Output update(const Measurement& m, const Reference& ref, const ActuatorFeedback& fb,
                        double dt) = 0;

  virtual std::vector<ParamInfo> parameters() const = 0;
  virtual double get(std::string_view param) const = 0;
  // Throws std::invalid_argument naming the parameter and its range when unknown or out of range.
  virtual void set(std::string_view param, double value) = 0;

  virtual std::vector<SignalInfo> signals() const = 0;
  // Current values, in the order of signals(); out.size() == signals().size().
  virtual void signal_values(std::span<double> out) const = 0;
};

using ControllerPtr = std::unique_ptr<Controller>;

}  // namespace divesim::control
