// `divesim linearize`: a scenario's vehicle linearised at the scenario's speed and depth. The trim
// (thrust or propeller rpm, fin angles, pitch) from the vehicle's own force model, the dive-plane
// transfer functions stern -> pitch and stern -> depth and rudder -> yaw rate (model/linearization.hpp),
// and, for a controller whose loops are linear (the cascade PID and its pitch loop), the open loops'
// gain and phase margins (control/pid_loops.hpp). For the thesis' printed plant ([physics] plant =
// "thesis_tf") the transfer functions are eq. 3.6 itself; for a coefficient vehicle (INFANTE) the
// force model's theta/delta_s and eq. 3.6 are both given, side by side.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/linearization.hpp"
#include "model/loop_margins.hpp"
#include "scenario/scenario.hpp"

namespace divesim::sim {

struct NamedTransfer {
  std::string name;    // "stern_to_pitch", "stern_to_depth", "rudder_to_yaw_rate"
  std::string label;   // "theta/delta_s" (for people)
  std::string unit;    // of the gain: "rad/rad", "m/rad", "(rad/s)/rad"
  std::string source;  // what it was computed from
  model::TransferFunction tf;
};

struct LoopAnalysis {
  std::string name;   // "pitch", "depth"
  std::string label;  // "pitch PID loop, broken at the stern plane"
  model::TransferFunction open_loop;
  model::LoopMargins margins;
};

struct LinearAnalysis {
  std::string scenario, vehicle, model, plant, controller;
  double speed = 0.0, depth = 0.0;  // [m/s, m]
  model::Propulsion propulsion = model::Propulsion::Thrust;
  model::Trim trim;
  std::vector<NamedTransfer> transfers;
  // Coefficient vehicles: theta/delta_s of the force model and of the thesis' eq. 3.6, in that order.
  std::vector<NamedTransfer> thesis_comparison;
  std::vector<LoopAnalysis> loops;
  std::string loops_note;                  // why there are no (or only some) margins
  double omega_lo = 1e-3, omega_hi = 1e2;  // the Bode plot's range [rad/s]
};

// Throws std::invalid_argument when the scenario's speed is not positive (nothing to trim about).
LinearAnalysis analyse_linear(const scenario::Scenario& s);

// linearization.json: everything above, bode_png the figure's file name (empty: none written).
std::string linear_analysis_json(const LinearAnalysis& a, const std::string& bode_png);

// The report `divesim linearize` prints.
std::string linear_analysis_text(const LinearAnalysis& a);

// "(-0.05235 s - 0.04714)/(s^3 + 2.805 s^2 + 1.375 s + 0.1372)" with `digits` significant digits.
std::string format_transfer_function(const model::TransferFunction& tf, int digits = 4);

}  // namespace divesim::sim
