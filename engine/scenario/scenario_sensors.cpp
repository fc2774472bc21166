// [sensors] and [estimator] sections of a scenario (docs/scenario-format.md; models in
// docs/environment.md §6-7). One sub-table per sensor channel, keys in the channel's own unit:
//   [sensors.depth]  sigma_m, bias_m, rate_hz        [sensors.pitch]  sigma_deg, bias_deg, rate_hz
//   [sensors.q]      sigma_deg_s, ...               [sensors.accel_z] sigma_m_s2, ...
// Channels not written are perfect (no noise, no bias, a new sample at every control tick).
#include <array>
#include <string_view>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_disturbance_sections.hpp"

namespace divesim::scenario::sections {
namespace {

constexpr std::array<std::string_view, 3> kEstimators = {"raw", "complementary", "kalman"};

struct ChannelSpelling {
  std::string_view suffix;  // unit part of the key names
  std::string_view unit;    // for messages
  bool degrees;             // the file says degrees, the model radians
  double sigma_max;         // a plausibility bound in the file's unit
};

ChannelSpelling spelling(world::Channel c) {
  using world::Channel;
  switch (c) {
    case Channel::X:
    case Channel::Y:
      return {"m", "m", false, 1000};
    case Channel::Depth:
      return {"m", "m", false, 100};
    case Channel::Roll:
    case Channel::Pitch:
    case Channel::Yaw:
      return {"deg", "deg", true, 90};
    case Channel::U:
    case Channel::V:
    case Channel::W:
      return {"m_s", "m/s", false, 10};
    case Channel::P:
    case Channel::Q:
    case Channel::R:
      return {"deg_s", "deg/s", true, 90};
    default:
      return {"m_s2", "m/s^2", false, 100};  // accelerometers
  }
}

world::ChannelParams parse_channel(TableReader t, const ChannelSpelling& s) {
  world::ChannelParams c;
  const std::string suffix(s.suffix);
  c.sigma = to_si(t.number_or("sigma_" + suffix, 0.0, Range::closed(0, s.sigma_max), s.unit), s.degrees);
  c.bias =
      to_si(t.number_or("bias_" + suffix, 0.0, Range::closed(-s.sigma_max, s.sigma_max), s.unit), s.degrees);
  c.rate_hz = t.number_or("rate_hz", 0.0, Range::closed(0, 1000), "Hz");
  return c;
}

// Degrees-based keys of the pitch filter: "<stem>_deg" or "<stem>_deg_s" in the file.
double degrees_or(TableReader t, const std::string& key, double fallback_rad, const Range& range,
                  std::string_view unit) {
  // The default stays the exact radian value rather than making a round trip through degrees.
  const auto written = t.optional_number(key, range, unit);
  return written ? common::deg_to_rad(*written) : fallback_rad;
}

world::EstimatorParams parse_estimator(TableReader e) {
  world::EstimatorParams p;
  p.kind = world::estimator_kind_from_name(e.choice_or("kind", kEstimators, "raw"));
  p.use_accelerometer = e.boolean_or("use_accelerometer", p.use_accelerometer);

  TableReader depth = e.section("depth");
  auto& dc = p.depth_complementary;
  dc.crossover = depth.number_or("crossover_rad_s", dc.crossover, Range::open_closed(0, 100), "rad/s");
  dc.estimate_accel_bias = depth.boolean_or("estimate_accel_bias", dc.estimate_accel_bias);
  auto& dk = p.depth_kalman;
  dk.depth_sigma = depth.number_or("depth_sigma_m", dk.depth_sigma, Range::open_closed(0, 100), "m");
  dk.accel_sigma = depth.number_or("accel_sigma_m_s2", dk.accel_sigma, Range::closed(0, 100), "m/s^2");
  dk.accel_bias_walk = depth.number_or("accel_bias_walk_m_s2_sqrt_s", dk.accel_bias_walk,
                                       Range::closed(0, 10), "m/s^2/sqrt(s)");
  dk.accel_psd = depth.number_or("accel_psd_m2_s3", dk.accel_psd, Range::closed(0, 100), "m^2/s^3");
  dk.initial_rate_sigma =
      depth.number_or("initial_rate_sigma_m_s", dk.initial_rate_sigma, Range::closed(0, 10), "m/s");
  dk.initial_bias_sigma =
      depth.number_or("initial_bias_sigma_m_s2", dk.initial_bias_sigma, Range::closed(0, 10), "m/s^2");

  TableReader pitch = e.section("pitch");
  auto& pc = p.pitch_complementary;
  pc.crossover = pitch.number_or("crossover_rad_s", pc.crossover, Range::open_closed(0, 100), "rad/s");
  pc.estimate_bias = pitch.boolean_or("estimate_bias", pc.estimate_bias);
  auto& pk = p.pitch_kalman;
  pk.pitch_sigma = degrees_or(pitch, "pitch_sigma_deg", pk.pitch_sigma, Range::open_closed(0, 90), "deg");
  pk.gyro_sigma = degrees_or(pitch, "gyro_sigma_deg_s", pk.gyro_sigma, Range::closed(0, 90), "deg/s");
  pk.gyro_bias_walk = degrees_or(pitch, "gyro_bias_walk_deg_s_sqrt_s", pk.gyro_bias_walk,
                                 Range::closed(0, 10), "deg/s/sqrt(s)");
  pk.initial_bias_sigma =
      degrees_or(pitch, "initial_bias_sigma_deg_s", pk.initial_bias_sigma, Range::closed(0, 90), "deg/s");
  return p;
}

void write_estimator(const world::EstimatorParams& p, TomlWriter& out) {
  out.table("estimator");
  out.string("kind", world::estimator_kind_name(p.kind));
  out.boolean("use_accelerometer", p.use_accelerometer);
  out.table("estimator.depth");
  out.number("crossover_rad_s", p.depth_complementary.crossover);
  out.boolean("estimate_accel_bias", p.depth_complementary.estimate_accel_bias);
  out.number("depth_sigma_m", p.depth_kalman.depth_sigma);
  out.number("accel_sigma_m_s2", p.depth_kalman.accel_sigma);
  out.number("accel_bias_walk_m_s2_sqrt_s", p.depth_kalman.accel_bias_walk);
  out.number("accel_psd_m2_s3", p.depth_kalman.accel_psd);
  out.number("initial_rate_sigma_m_s", p.depth_kalman.initial_rate_sigma);
  out.number("initial_bias_sigma_m_s2", p.depth_kalman.initial_bias_sigma);
  out.table("estimator.pitch");
  out.number("crossover_rad_s", p.pitch_complementary.crossover);
  out.boolean("estimate_bias", p.pitch_complementary.estimate_bias);
  out.raw("pitch_sigma_deg", common::format_degrees_exact(p.pitch_kalman.pitch_sigma));
  out.raw("gyro_sigma_deg_s", common::format_degrees_exact(p.pitch_kalman.gyro_sigma));
  out.raw("gyro_bias_walk_deg_s_sqrt_s", common::format_degrees_exact(p.pitch_kalman.gyro_bias_walk));
  out.raw("initial_bias_sigma_deg_s", common::format_degrees_exact(p.pitch_kalman.initial_bias_sigma));
}

}  // namespace

SensorsConfig parse_sensors(TableReader sensors, TableReader estimator) {
  SensorsConfig c;
  if (sensors.present()) {
    world::SensorParams p;
    for (std::size_t i = 0; i < world::kChannelCount; ++i) {
      const auto channel = static_cast<world::Channel>(i);
      p.channels[i] = parse_channel(sensors.section(world::channel_name(channel)), spelling(channel));
    }
    c.sensors = p;
  }
  if (estimator.present()) {
    c.estimator = parse_estimator(estimator);
    if (!sensors.present())
      estimator.table_error(
          "table 'estimator': an estimator filters sensor readings; add a [sensors] section");
  }
  return c;
}

void write_sensors(const SensorsConfig& c, TomlWriter& out) {
  if (!c.sensors) return;
  out.table("sensors");
  for (std::size_t i = 0; i < world::kChannelCount; ++i) {
    const auto channel = static_cast<world::Channel>(i);
    const world::ChannelParams& p = c.sensors->channels[i];
    if (p.sigma == 0.0 && p.bias == 0.0 && p.rate_hz == 0.0) continue;  // a perfect channel
    const ChannelSpelling s = spelling(channel);
    const std::string suffix(s.suffix);
    out.table("sensors." + std::string(world::channel_name(channel)));
    out.raw("sigma_" + suffix, from_si(p.sigma, s.degrees));
    out.raw("bias_" + suffix, from_si(p.bias, s.degrees));
    out.number("rate_hz", p.rate_hz);
  }
  write_estimator(c.estimator, out);
}

}  // namespace divesim::scenario::sections
