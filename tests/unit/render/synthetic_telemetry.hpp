// Telemetry made up for the renderer's tests: smooth, deterministic, with every field the renderer draws
// (no simulation needed, so the tests pin the renderer alone).
#pragma once

#include "telemetry/telemetry.hpp"

namespace divesim::render::testing {

// A dive from 2 m toward a 10 m reference at about 1 m/s with a gentle turn: depth approaches the
// reference exponentially, pitch follows the descent angle, the stern plane and two adaptive "signals"
// move. Samples at rate_hz over duration_s.
telemetry::Telemetry synthetic_dive(double duration_s = 120.0, double rate_hz = 10.0);

// Two identical samples one second apart: the vehicle held at a given depth and attitude, with the given
// stern-plane angle (radians), for frame-content tests.
telemetry::Telemetry still_vehicle(double depth_m, double pitch_rad, double stern_rad = 0.0,
                                   double yaw_rad = 0.0);

}  // namespace divesim::render::testing
