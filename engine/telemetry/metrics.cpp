#include "telemetry/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/json_string.hpp"
#include "common/number_format.hpp"

namespace divesim::telemetry {
namespace {

void check_series(std::span<const double> t, std::span<const double> y, std::span<const double> r) {
  if (t.size() < 2 || y.size() != t.size() || r.size() != t.size())
    throw std::invalid_argument("step_response: t, y and r need equal lengths of at least 2");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1])) throw std::invalid_argument("step_response: time must increase strictly");
}

// First time from `from` on after which |y - target| <= band until the end; NaN if it ends outside.
double settling_time(std::span<const double> t, std::span<const double> y, std::size_t from, double target,
                     double band) {
  for (std::size_t k = t.size(); k-- > from;)
    if (!(std::abs(y[k] - target) <= band)) return k + 1 < t.size() ? t[k + 1] - t[from] : kNoValue;
  return 0.0;
}

}  // namespace

double integral_absolute_error(std::span<const double> t, std::span<const double> y,
                               std::span<const double> r) {
  check_series(t, y, r);
  double sum = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    sum += 0.5 * (std::abs(r[k] - y[k]) + std::abs(r[k - 1] - y[k - 1])) * (t[k] - t[k - 1]);
  return sum;
}

double actuator_travel(std::span<const double> angle) {
  double sum = 0.0;
  for (std::size_t k = 1; k < angle.size(); ++k) sum += std::abs(angle[k] - angle[k - 1]);
  return sum;
}

double time_at_limit(std::span<const double> t, std::span<const double> angle, double limit,
                     double tolerance) {
  if (t.size() != angle.size()) throw std::invalid_argument("time_at_limit: t and angle differ in length");
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    if (std::abs(angle[k]) >= limit - tolerance) sum += t[k + 1] - t[k];
  return sum;
}

StepResponse step_response(std::span<const double> t, std::span<const double> y, std::span<const double> r,
                           double final_window) {
  check_series(t, y, r);
  StepResponse s;
  // The manoeuvre: the last change of the reference, walked back over the samples of a ramp (each
  // of which changes it), or the start when it never changes.
  std::size_t start = 0;
  for (std::size_t k = t.size() - 1; k > 0; --k)
    if (r[k] != r[k - 1]) {
      start = k;
      break;
    }
  while (start > 1 && r[start - 1] != r[start - 2]) --start;
  s.step_time = t[start];
  s.initial = y[start];
  s.target = r.back();
  s.iae = integral_absolute_error(t, y, r);
  double square_integral = 0.0;
  s.max_error = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double e = r[k] - y[k];
    s.max_error = std::max(s.max_error, std::abs(e));
    if (k > 0) {
      const double previous = r[k - 1] - y[k - 1];
      square_integral += 0.5 * (e * e + previous * previous) * (t[k] - t[k - 1]);
    }
  }
  s.rms_error = std::sqrt(square_integral / (t.back() - t.front()));
  const double step = s.target - s.initial;

  double window_sum = 0.0, window_time = 0.0;
  const double window_start = t.back() - final_window;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] > window_start) {
      const double dt = t[k] - std::max(t[k - 1], window_start);
      window_sum += 0.5 * (y[k] + y[k - 1]) * dt;
      window_time += dt;
    }
  s.steady_state_error = s.target - (window_time > 0 ? window_sum / window_time : y.back());
  if (step == 0.0) return s;  // nothing to rise to: only IAE and the steady error mean something

  double extreme = 0.0;  // progress along the step, as a fraction
  for (std::size_t k = start; k < t.size(); ++k) {
    const double progress = (y[k] - s.initial) / step;
    if (std::isnan(s.rise_time) && progress >= 0.9) s.rise_time = t[k] - s.step_time;
    extreme = std::max(extreme, progress);
  }
  s.overshoot = 100.0 * std::max(0.0, extreme - 1.0);
  s.settling_time_5 = settling_time(t, y, start, s.target, 0.05 * std::abs(step));
  s.settling_time_2 = settling_time(t, y, start, s.target, 0.02 * std::abs(step));
  return s;
}

RunMetrics compute_metrics(const Telemetry& telemetry, double stern_limit, double final_window) {
  const auto& samples = telemetry.samples;
  if (samples.empty()) throw std::invalid_argument("compute_metrics: the telemetry has no samples");
  RunMetrics m;
  m.scenario = telemetry.scenario;
  m.controller = telemetry.controller;
  m.complete = telemetry.complete;
  m.duration = samples.back().t - samples.front().t;
  const auto& last = samples.back();
  m.final_depth = last.z;
  m.final_pitch = last.pitch;
  m.final_speed = last.u;

  std::vector<double> t, z, depth_ref, pitch, pitch_cmd, stern;
  bool depth_tracked = true, pitch_tracked = true;
  for (const auto& s : samples) {
    t.push_back(s.t);
    z.push_back(s.z);
    depth_ref.push_back(s.depth_ref);
    pitch.push_back(s.pitch);
    pitch_cmd.push_back(s.pitch_cmd);
    stern.push_back(s.stern);
    depth_tracked = depth_tracked && std::isfinite(s.depth_ref);
    pitch_tracked = pitch_tracked && std::isfinite(s.pitch_cmd);
  }
  if (samples.size() >= 2) {
    if (depth_tracked)
      m.depth = step_response(t, z, depth_ref, final_window);
    else if (pitch_tracked)
      m.pitch = step_response(t, pitch, pitch_cmd, final_window);
  }
  const auto [lo, hi] = std::minmax_element(pitch.begin(), pitch.end());
  m.pitch_min = *lo;
  m.pitch_max = *hi;
  m.pitch_excursion = std::max(std::abs(*lo), std::abs(*hi));
  m.stern_travel = actuator_travel(stern);
  m.stern_time_saturated = time_at_limit(t, stern, stern_limit);
  m.stern_saturated_fraction = m.duration > 0 ? m.stern_time_saturated / m.duration : 0.0;
  return m;
}

namespace {

using common::json_number;
using common::json_string;

void write_step(std::ostringstream& o, const char* name, const StepResponse& s, const char* unit) {
  const std::string u = unit;
  o << "  \"" << name << "\": {\n"
    << "    \"step_time_s\": " << json_number(s.step_time) << ",\n"
    << "    \"initial_" << u << "\": " << json_number(s.initial) << ",\n"
    << "    \"target_" << u << "\": " << json_number(s.target) << ",\n"
    << "    \"rise_time_t90_s\": " << json_number(s.rise_time) << ",\n"
    << "    \"settling_time_5pct_s\": " << json_number(s.settling_time_5) << ",\n"
    << "    \"settling_time_2pct_s\": " << json_number(s.settling_time_2) << ",\n"
    << "    \"overshoot_pct\": " << json_number(s.overshoot) << ",\n"
    << "    \"steady_state_error_" << u << "\": " << json_number(s.steady_state_error) << ",\n"
    << "    \"iae_" << u << "_s\": " << json_number(s.iae) << ",\n"
    << "    \"rms_error_" << u << "\": " << json_number(s.rms_error) << ",\n"
    << "    \"max_error_" << u << "\": " << json_number(s.max_error) << "\n"
    << "  },\n";
}

}  // namespace

std::string metrics_json(const RunMetrics& m) {
  std::ostringstream o;
  o << "{\n"
    << "  \"scenario\": " << json_string(m.scenario) << ",\n"
    << "  \"controller\": " << json_string(m.controller) << ",\n"
    << "  \"complete\": " << (m.complete ? "true" : "false") << ",\n"
    << "  \"duration_s\": " << json_number(m.duration) << ",\n";
  if (m.depth) write_step(o, "depth", *m.depth, "m");
  if (m.pitch) write_step(o, "pitch", *m.pitch, "rad");
  o << "  \"pitch_min_rad\": " << json_number(m.pitch_min) << ",\n"
    << "  \"pitch_max_rad\": " << json_number(m.pitch_max) << ",\n"
    << "  \"pitch_excursion_rad\": " << json_number(m.pitch_excursion) << ",\n"
    << "  \"stern_travel_rad\": " << json_number(m.stern_travel) << ",\n"
    << "  \"stern_time_saturated_s\": " << json_number(m.stern_time_saturated) << ",\n"
    << "  \"stern_saturated_fraction\": " << json_number(m.stern_saturated_fraction) << ",\n"
    << "  \"final_depth_m\": " << json_number(m.final_depth) << ",\n"
    << "  \"final_pitch_rad\": " << json_number(m.final_pitch) << ",\n"
    << "  \"final_speed_m_s\": " << json_number(m.final_speed) << "\n"
    << "}\n";
  return o.str();
}

}  // namespace divesim::telemetry
