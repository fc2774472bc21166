// Closed-loop figures of merit, as pure functions of time series or of a recorded Telemetry (so
// they can be recomputed from any telemetry.csv): step-response figures (rise time t90, settling
// time to 5 % and 2 %, overshoot, steady-state error, IAE), pitch excursion, stern-plane travel and
// time saturated; and metrics.json, written with deterministic formatting.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>

#include "telemetry/telemetry.hpp"

namespace divesim::telemetry {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// The response y to the last manoeuvre of the reference r: its last step, or its last ramp from
// where the ramp began (a ramp changes r at every sample; measuring from its end would compare the
// vehicle with itself), or, when r never changes, the difference between r and the initial y.
// NaN for a figure the run never reached. The error figures (IAE, RMS, max) cover the whole run,
// so they also judge how a profile of several steps and ramps was tracked.
struct StepResponse {
  double step_time = kNoValue;           // when the step started [s]
  double initial = kNoValue;             // y at step_time
  double target = kNoValue;              // final reference
  double rise_time = kNoValue;           // t90: from step_time until y first covers 90 % of the step [s]
  double settling_time_5 = kNoValue;     // from step_time until y stays within 5 % of the step [s]
  double settling_time_2 = kNoValue;     // ... within 2 % [s]
  double overshoot = kNoValue;           // largest excursion past the target, % of the step (>= 0)
  double steady_state_error = kNoValue;  // target - mean y over the final window (signed)
  double iae = kNoValue;                 // integral of |r - y| dt over the whole series
  double rms_error = kNoValue;           // sqrt(integral of (r - y)^2 dt / duration)
  double max_error = kNoValue;           // max |r - y| over the whole series
};

// t, y, r of equal length >= 2, t strictly increasing. final_window: the trailing time span over
// which the steady-state error is averaged [s] (clipped to the series). Throws
// std::invalid_argument on malformed input.
StepResponse step_response(std::span<const double> t, std::span<const double> y, std::span<const double> r,
                           double final_window = 30.0);

// Integral of |r - y| dt (trapezoidal).
double integral_absolute_error(std::span<const double> t, std::span<const double> y,
                               std::span<const double> r);
// Sum of |delta_k - delta_{k-1}| [rad]: how far the stern plane travelled (wear, energy).
double actuator_travel(std::span<const double> angle);
// Time with |angle| within tolerance of limit [s], each sample counting for the interval to the next.
double time_at_limit(std::span<const double> t, std::span<const double> angle, double limit,
                     double tolerance = 1e-6);

struct RunMetrics {
  std::string scenario, controller;
  double duration = 0;                  // [s]
  std::optional<StepResponse> depth;    // when the run tracked a depth reference
  std::optional<StepResponse> pitch;    // when it tracked a pitch command and no depth reference
  double pitch_min = 0, pitch_max = 0;  // [rad]
  double pitch_excursion = 0;           // max |theta| [rad]
  double stern_travel = 0;              // [rad]
  double stern_time_saturated = 0;      // [s] at the stern-plane angle limit
  double stern_saturated_fraction = 0;  // of the run
  double final_depth = 0, final_pitch = 0, final_speed = 0;
  bool complete = true;
};

// stern_limit: the stern plane's mechanical limit [rad] (the scenario's actuator setting).
RunMetrics compute_metrics(const Telemetry& telemetry, double stern_limit, double final_window = 30.0);

// metrics.json: SI units in the key names, numbers in shortest round-trip form, NaN as null, keys
// in a fixed order; the same run always gives the same bytes.
std::string metrics_json(const RunMetrics& metrics);

}  // namespace divesim::telemetry
