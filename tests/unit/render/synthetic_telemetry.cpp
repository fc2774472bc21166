#include "synthetic_telemetry.hpp"

#include <cmath>

namespace divesim::render::testing {

telemetry::Telemetry synthetic_dive(double duration_s, double rate_hz) {
  telemetry::Telemetry t;
  t.scenario = "synthetic_dive";
  t.controller = "fuzzy_mrac";
  t.gains = {{"gamma", 0.5}, {"omega_m_rad_s", 0.2}, {"E_m", 3.0}};
  t.signal_names = {"vartheta1[-]", "vartheta2[-]"};
  const auto n = static_cast<int>(std::lround(duration_s * rate_hz));
  constexpr double tau = 30.0, z0 = 2.0, z_ref = 10.0, u = 1.0;
  for (int k = 0; k <= n; ++k) {
    telemetry::Sample s;
    s.t = k / rate_hz;
    const double decay = std::exp(-s.t / tau);
    s.z = z_ref + (z0 - z_ref) * decay;
    const double z_rate = (z_ref - z0) / tau * decay;
    s.yaw = 0.004 * s.t;
    s.x = 60.0 * std::sin(0.004 * s.t) / 0.24;  // along the slow turn at u
    s.y = 60.0 * (1.0 - std::cos(0.004 * s.t)) / 0.24;
    s.pitch = -std::atan2(z_rate, u);
    s.pitch_cmd = 1.2 * s.pitch;
    s.u = u;
    s.w = z_rate * std::cos(s.pitch);
    s.q = 0.0;
    s.stern_cmd = 0.3 * decay + 0.02 * std::sin(0.3 * s.t);
    s.stern = 0.3 * decay;
    s.thrust_cmd = s.thrust = 35.0;
    s.depth_ref = z_ref;
    s.speed_ref = u;
    s.signals = {1.0 + 0.8 * (1.0 - decay), 1.0 + 0.3 * std::sin(0.05 * s.t)};
    t.samples.push_back(s);
  }
  return t;
}

telemetry::Telemetry still_vehicle(double depth_m, double pitch_rad, double stern_rad, double yaw_rad) {
  telemetry::Telemetry t;
  t.scenario = "still";
  t.controller = "open_loop";
  for (double time : {0.0, 1.0}) {
    telemetry::Sample s;
    s.t = time;
    s.z = depth_m;
    s.pitch = pitch_rad;
    s.yaw = yaw_rad;
    s.stern = s.stern_cmd = stern_rad;
    s.thrust = s.thrust_cmd = 10.0;
    s.u = 0.5;
    s.depth_ref = std::nan("");
    s.pitch_cmd = std::nan("");
    s.speed_ref = std::nan("");
    t.samples.push_back(s);
  }
  return t;
}

}  // namespace divesim::render::testing
