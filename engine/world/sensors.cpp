#include "world/sensors.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/kinematics.hpp"

namespace divesim::world {

namespace {
constexpr std::array<std::string_view, kChannelCount> kNames = {
    "x", "y", "depth", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r", "accel_x", "accel_y", "accel_z"};
// Sample times are multiples of 1/rate; a read up to this much before one still takes it, so that
// ticks of dt = 0.02 s meet a 10 Hz sensor at every fifth tick despite rounding of k * dt.
constexpr double kTimeSlack = 1e-9;

bool is_wrapped_angle(std::size_t i) {
  return i == static_cast<std::size_t>(Channel::Roll) || i == static_cast<std::size_t>(Channel::Yaw);
}
}  // namespace

std::string_view channel_name(Channel c) {
  const auto i = static_cast<std::size_t>(c);
  if (i >= kChannelCount) throw std::invalid_argument("channel_name: not a channel");
  return kNames[i];
}

Channel channel_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kChannelCount; ++i)
    if (kNames[i] == name) return static_cast<Channel>(i);
  std::string all;
  for (std::string_view n : kNames) all += (all.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument("unknown sensor channel \"" + std::string(name) + "\" (channels: " + all + ")");
}

void validate(const SensorParams& p) {
  for (std::size_t i = 0; i < kChannelCount; ++i) {
    const ChannelParams& c = p.channels[i];
    const std::string where = "sensor " + std::string(kNames[i]);
    if (!(c.sigma >= 0.0) || !std::isfinite(c.sigma))
      throw std::invalid_argument(where + ": sigma must be finite and >= 0");
    if (!std::isfinite(c.bias)) throw std::invalid_argument(where + ": bias must be finite");
    if (!(c.rate_hz >= 0.0) || !std::isfinite(c.rate_hz))
      throw std::invalid_argument(where + ": rate_hz must be finite and >= 0");
  }
  if (!(p.gravity > 0.0)) throw std::invalid_argument("sensors: gravity must be > 0");
}

model::Vec3 SensorReadings::specific_force() const {
  return {(*this)[Channel::AccelX], (*this)[Channel::AccelY], (*this)[Channel::AccelZ]};
}

control::Measurement SensorReadings::measurement() const {
  control::Measurement m;
  m.t = t;
  m.x = (*this)[Channel::X];
  m.y = (*this)[Channel::Y];
  m.z = (*this)[Channel::Depth];
  m.phi = (*this)[Channel::Roll];
  m.theta = (*this)[Channel::Pitch];
  m.psi = (*this)[Channel::Yaw];
  m.u = (*this)[Channel::U];
  m.v = (*this)[Channel::V];
  m.w = (*this)[Channel::W];
  m.p = (*this)[Channel::P];
  m.q = (*this)[Channel::Q];
  m.r = (*this)[Channel::R];
  m.z_dot = -m.u * std::sin(m.theta) + m.v * std::cos(m.theta) * std::sin(m.phi) +
            m.w * std::cos(m.theta) * std::cos(m.phi);
  return m;
}

std::array<double, kChannelCount> true_channel_values(const TrueMotion& truth, double gravity) {
  const model::Vec6& eta = truth.state.eta;
  const model::Vec6& nu = truth.state.nu;
  const model::Mat3 r = model::rotation_zyx(eta(3), eta(4), eta(5));
  const model::Vec3 v = nu.head<3>();
  const model::Vec3 omega = nu.tail<3>();
  const model::Vec3 f =
      truth.nu_dot.head<3>() + omega.cross(v) - r.transpose() * model::Vec3(0.0, 0.0, gravity);
  const model::Vec3 through_water = v - truth.current_body;
  return {
      eta(0), eta(1), eta(2), eta(3), eta(4), eta(5), through_water.x(), through_water.y(), through_water.z(),
      nu(3),  nu(4),  nu(5),  f.x(),  f.y(),  f.z()};
}

SensorSuite::SensorSuite(const SensorParams& params, Rng& rng) : params_(params) {
  validate(params_);
  for (ChannelState& s : state_) {
    s.noise = derive_stream(rng);
    s.noise_initial = s.noise;
  }
}

void SensorSuite::reset() {
  for (ChannelState& s : state_) {
    s.noise = s.noise_initial;
    s.held = 0.0;
    s.next_sample_t = 0.0;
    s.sampled = false;
  }
}

SensorReadings SensorSuite::read(const TrueMotion& truth) {
  const std::array<double, kChannelCount> exact = true_channel_values(truth, params_.gravity);
  SensorReadings out;
  out.t = truth.t;
  for (std::size_t i = 0; i < kChannelCount; ++i) {
    const ChannelParams& c = params_.channels[i];
    ChannelState& s = state_[i];
    const bool due = !s.sampled || c.rate_hz == 0.0 || truth.t + kTimeSlack >= s.next_sample_t;
    if (due) {
      double value = exact[i] + c.bias;
      if (c.sigma > 0.0) value += c.sigma * standard_normal(s.noise);
      // Wrap only what left (-pi, pi]: wrap_angle's arithmetic would move an in-range value by an ulp.
      const bool outside = value > std::numbers::pi || value <= -std::numbers::pi;
      s.held = is_wrapped_angle(i) && outside ? model::wrap_angle(value) : value;
      s.sampled = true;
      if (c.rate_hz > 0.0)
        s.next_sample_t = (std::floor((truth.t + kTimeSlack) * c.rate_hz) + 1.0) / c.rate_hz;
    }
    out.value[i] = s.held;
    out.fresh[i] = due;
  }
  return out;
}

}  // namespace divesim::world
