// The one record that flows from the simulation to files, plots, the renderer and the GUI
// (design.md §2). The renderer draws a Sample and never reaches into Bullet or the controllers,
// so a video can be made from a recorded telemetry.csv as well.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace divesim::telemetry {

struct Sample {
  double t = 0;                                     // [s]
  double x = 0, y = 0, z = 0;                       // NED position [m]
  double roll = 0, pitch = 0, yaw = 0;              // [rad]
  double u = 0, v = 0, w = 0, p = 0, q = 0, r = 0;  // body velocity [m/s, rad/s]
  double stern_cmd = 0, stern = 0;                  // commanded / applied stern plane [rad]
  double rudder_cmd = 0, rudder = 0;                // commanded / applied rudder [rad]
  double thrust_cmd = 0, thrust = 0;                // [N]
  double depth_ref = 0;                             // depth reference [m] (NaN when open loop)
  double pitch_cmd = 0;                             // pitch command to the inner loop [rad] (NaN if none)
  double speed_ref = 0;                             // surge-speed reference [m/s] (NaN if none)
  // Vehicles with a propeller commanded in rpm (Telemetry::propeller): commanded and applied shaft
  // speed [rpm]. thrust_cmd / thrust then hold the thrust the hull feels, (1 - t) T, at the commanded
  // and the applied rpm and the speed of the sample.
  double propeller_rpm_cmd = 0, propeller_rpm = 0;
  std::vector<double> signals;  // controller internals, names in Telemetry
};

struct Telemetry {
  std::string scenario;                   // scenario name
  std::string controller;                 // controller name ("open_loop" when none)
  std::map<std::string, double> gains;    // the controller's parameters as run
  std::vector<std::string> signal_names;  // with units, e.g. "vartheta1[-]"
  bool propeller = false;                 // the propeller columns are recorded (vehicles driven in rpm)
  // How to present the controller, from its own declarations (control::SignalInfo, ParamInfo; filled
  // by sim::describe_controller, not stored in telemetry.csv, filled again from the registry when a
  // recorded run is replayed): the signals that explain it (entries of signal_names), the names of
  // the gains and signals that are 0/1 internal flags, and the gains' units.
  std::vector<std::string> explaining_signals;
  std::vector<std::string> flags;
  std::map<std::string, std::string> gain_units;
  std::vector<Sample> samples;
  bool complete = true;     // false when the run stopped early (NaN, divergence, signal)
  std::string stop_reason;  // why it stopped early
};

}  // namespace divesim::telemetry
