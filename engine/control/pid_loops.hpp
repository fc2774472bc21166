// The open loops of the cascade PID autopilot (control/pitch_pid_law.hpp, control/pid_depth.hpp)
// about a trim, for gain and phase margins (model/loop_margins.hpp). Linear parts only: no limits,
// no conditional integration, the feed-forward and the prefilter outside the loop. Both loops are
// written as negative feedback 1 + L(s) = 0.
//
// Pitch loop: delta_s = K(s) (theta - theta_d) with K(s) = g (K_d s^2 + K_p s + K_i)/s (K_d acts on
// q = s theta, the same in the loop), g the gain schedule (u_ref/u)^2, and the stern plane's lag
// A(s) = 1/(T s + 1). The plant's theta/delta_s is negative (positive stern dives), so
//   L_pitch = -G_theta K A.
// Depth loop, broken at the depth error: theta_d = -C(s) (z_f - z) with C(s) = K_pz + K_iz/s and
// the pitch loop closed,
//   L_depth = G_z K A C / (1 - K A G_theta).
#pragma once

#include "model/transfer_function.hpp"

namespace divesim::control {

struct PitchPidGains {
  double K_p = 0, K_d = 0, K_i = 0;
  double scale = 1.0;  // gain schedule at the trim speed
};

struct DepthPiGains {
  double K_pz = 0, K_iz = 0;  // K_pz at the trim speed (the speed blend applied)
};

// K(s) A(s): the stern plane per rad of pitch error, actuator lag included (lag 0: none).
model::TransferFunction pitch_pid_compensator(const PitchPidGains& g, double lag);

model::TransferFunction pitch_pid_open_loop(const model::TransferFunction& pitch, const PitchPidGains& g,
                                            double lag);

model::TransferFunction depth_pi_open_loop(const model::TransferFunction& pitch,
                                           const model::TransferFunction& depth, const PitchPidGains& g,
                                           const DepthPiGains& outer, double lag);

}  // namespace divesim::control
