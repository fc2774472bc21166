#include "render/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace divesim::render {
namespace {

double lerp(double a, double b, double s) {
  return a + (b - a) * s;
}

// NaN marks "no such signal" (open loop): keep it NaN rather than mixing it with a number.
double lerp_signal(double a, double b, double s) {
  if (std::isnan(a) || std::isnan(b)) return s < 0.5 ? a : b;
  return lerp(a, b, s);
}

double lerp_angle(double a, double b, double s) {
  const double two_pi = 2.0 * std::numbers::pi;
  double d = std::fmod(b - a, two_pi);
  if (d > std::numbers::pi) d -= two_pi;
  if (d < -std::numbers::pi) d += two_pi;
  return a + d * s;
}

}  // namespace

Timeline::Timeline(const telemetry::Telemetry& telemetry, double video_speed,
                   double propeller_rev_per_s_at_ref, double reference_thrust_N)
    : telemetry_(&telemetry) {
  const auto& samples = telemetry.samples;
  if (samples.empty()) throw std::invalid_argument("telemetry has no samples to render");
  if (!(video_speed > 0.0)) throw std::invalid_argument("video speed must be positive");
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (!(samples[i].t > samples[i - 1].t)) {
      throw std::invalid_argument("telemetry times must increase (sample " + std::to_string(i) + ")");
    }
  }
  const double rad_per_video_s = 2.0 * std::numbers::pi * propeller_rev_per_s_at_ref;
  spin_rate_.reserve(samples.size());
  for (const auto& s : samples) {
    const double relative = std::sqrt(std::abs(s.thrust) / reference_thrust_N);
    spin_rate_.push_back(std::copysign(rad_per_video_s * std::min(relative, 2.0), s.thrust) / video_speed);
  }
  propeller_angle_.assign(samples.size(), 0.0);
  for (std::size_t i = 1; i < samples.size(); ++i) {  // trapezoidal integration of the spin rate
    propeller_angle_[i] = propeller_angle_[i - 1] +
                          0.5 * (spin_rate_[i] + spin_rate_[i - 1]) * (samples[i].t - samples[i - 1].t);
  }
  min_ = max_ = Eigen::Vector3d(samples.front().x, samples.front().y, samples.front().z);
  for (const auto& s : samples) {
    const Eigen::Vector3d p(s.x, s.y, s.z);
    min_ = min_.cwiseMin(p);
    max_ = max_.cwiseMax(p);
    max_depth_ = std::max(max_depth_, s.z);
    if (std::isfinite(s.depth_ref)) max_depth_ = std::max(max_depth_, s.depth_ref);
  }
}

double Timeline::start_time() const {
  return telemetry_->samples.front().t;
}
double Timeline::end_time() const {
  return telemetry_->samples.back().t;
}

std::size_t Timeline::index_at(double t) const {
  const auto& samples = telemetry_->samples;
  const auto after = std::upper_bound(samples.begin(), samples.end(), t,
                                      [](double time, const telemetry::Sample& s) { return time < s.t; });
  if (after == samples.begin()) return 0;
  return static_cast<std::size_t>(std::distance(samples.begin(), after) - 1);
}

telemetry::Sample Timeline::at(double t) const {
  const auto& samples = telemetry_->samples;
  const std::size_t i = index_at(t);
  if (t <= samples.front().t || i + 1 >= samples.size()) {
    telemetry::Sample s = samples[i];
    s.t = std::clamp(t, start_time(), end_time());
    return s;
  }
  const telemetry::Sample& a = samples[i];
  const telemetry::Sample& b = samples[i + 1];
  const double f = (t - a.t) / (b.t - a.t);
  telemetry::Sample s;
  s.t = t;
  s.x = lerp(a.x, b.x, f);
  s.y = lerp(a.y, b.y, f);
  s.z = lerp(a.z, b.z, f);
  s.roll = lerp_angle(a.roll, b.roll, f);
  s.pitch = lerp_angle(a.pitch, b.pitch, f);
  s.yaw = lerp_angle(a.yaw, b.yaw, f);
  s.u = lerp(a.u, b.u, f);
  s.v = lerp(a.v, b.v, f);
  s.w = lerp(a.w, b.w, f);
  s.p = lerp(a.p, b.p, f);
  s.q = lerp(a.q, b.q, f);
  s.r = lerp(a.r, b.r, f);
  s.stern_cmd = lerp(a.stern_cmd, b.stern_cmd, f);
  s.stern = lerp(a.stern, b.stern, f);
  s.rudder_cmd = lerp(a.rudder_cmd, b.rudder_cmd, f);
  s.rudder = lerp(a.rudder, b.rudder, f);
  s.thrust_cmd = lerp(a.thrust_cmd, b.thrust_cmd, f);
  s.thrust = lerp(a.thrust, b.thrust, f);
  s.depth_ref = lerp_signal(a.depth_ref, b.depth_ref, f);
  s.pitch_cmd = lerp_signal(a.pitch_cmd, b.pitch_cmd, f);
  s.speed_ref = lerp_signal(a.speed_ref, b.speed_ref, f);
  s.signals.resize(std::min(a.signals.size(), b.signals.size()));
  for (std::size_t k = 0; k < s.signals.size(); ++k)
    s.signals[k] = lerp_signal(a.signals[k], b.signals[k], f);
  return s;
}

double Timeline::propeller_angle(double t) const {
  const auto& samples = telemetry_->samples;
  const std::size_t i = index_at(t);
  const double dt = std::clamp(t, start_time(), end_time()) - samples[i].t;
  return propeller_angle_[i] + spin_rate_[i] * dt;
}

}  // namespace divesim::render
