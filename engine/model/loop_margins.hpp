// Stability margins of a negative-feedback loop from its open-loop transfer function L(s) (the loop
// is stable with margin when 1 + L(j omega) stays away from zero): the gain crossover omega_gc where
// |L| = 1 and the phase margin 180 deg + arg L(j omega_gc); the phase crossover omega_pc where
// arg L = -180 deg (mod 360) and the gain margin -20 log10 |L(j omega_pc)|. Where there are several
// crossings, the smallest margin is reported (as MATLAB's margin does). Pure maths.
#pragma once

#include <optional>
#include <vector>

#include "model/transfer_function.hpp"

namespace divesim::model {

struct LoopMargins {
  std::optional<double> gain_crossover;   // omega_gc [rad/s]; none when |L| never crosses 1
  std::optional<double> phase_margin;     // [deg], wrapped to (-180, 180]
  std::optional<double> phase_crossover;  // omega_pc [rad/s]; none when the phase never reaches -180
  std::optional<double> gain_margin;      // [dB]; none (infinite) without a phase crossover
};

// Searches omega in [omega_lo, omega_hi] on a log grid of `points`, refined by bisection.
LoopMargins loop_margins(const TransferFunction& loop, double omega_lo, double omega_hi, int points = 2000);

// A frequency range that shows every pole and zero of the transfer functions: a decade below the
// slowest non-zero root to a decade above the fastest, in whole decades.
std::pair<double, double> bode_range(const std::vector<TransferFunction>& tfs);

// n frequencies spaced evenly in log10 from lo to hi.
std::vector<double> log_frequencies(double lo, double hi, int n);

}  // namespace divesim::model
