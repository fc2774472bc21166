// What the stern plane can physically achieve at a given surge speed (model.md §2.5), shared by the
// depth controllers that schedule their pitch-command limit with speed.
#pragma once

namespace divesim::control {

// Slowest speed the controllers divide by [m/s]: below it the fins have no authority anyway, and the
// clamp keeps u^2 terms finite when the vehicle is stopped.
inline constexpr double kMinControlSpeed = 0.1;

// Largest pitch command worth asking for at surge speed u [rad]: 8 deg at 0.5 m/s (the fin-limited
// steady pitch), 15 deg at 1.0 m/s, 20 deg at 1.5 m/s, 25 deg from 2.0 m/s; linear in between,
// 8 deg below 0.5 m/s, and never above the 30 deg of usual AUV practice.
double pitch_limit_for_speed(double u);

}  // namespace divesim::control
