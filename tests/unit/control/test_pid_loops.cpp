// The cascade PID's open loops (control/pid_loops.hpp) and their margins (model/loop_margins.hpp)
// against cases worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "control/pid_loops.hpp"
#include "model/loop_margins.hpp"

namespace divesim::control {
namespace {

using model::TransferFunction;

constexpr double kDegPerRadian = 180.0 / std::numbers::pi;

// Plant G(s) = −1/(s + 1)³ (negative like the dive plane's θ/δs), PID K_p = 2, K_i = 1, K_d = 1 so
// K(s) = (s² + 2 s + 1)/s = (s + 1)²/s, stern-plane lag T = 1 s: A(s) = 1/(s + 1). Then
//   L(s) = −G K A = (s + 1)²/(s (s + 1)⁴) = 1/(s (s + 1)²).
// Phase: −90° − 2 atan ω = −180° at atan ω = 45°, so ω_pc = 1 rad/s, where |L| = 1/(1 · 2) = 1/2:
//   gain margin 20 log10 2 = 6.0206 dB.
// Gain crossover: |L| = 1/(ω (1 + ω²)) = 1, i.e. ω³ + ω − 1 = 0; by Cardano
//   ω_gc = ∛(1/2 + √(31/108)) + ∛(1/2 − √(31/108)) = 0.6823278 rad/s,
//   phase margin 180° − 90° − 2 atan ω_gc = 90° − 2 atan(0.6823278) = 90° − 2 · 34.3069° = 21.3864°.
// The numbers agree to about 1e-5: the plant's triple root at −1 is found from its polynomial only to
// eps^(1/3), and one copy of it stays in L after the cancellation.
TEST(PidLoops, MarginsOfAPidLoopAgreeWithTheHandComputedCase) {
  const TransferFunction plant = TransferFunction::from_zeros_poles(-1.0, {}, {-1.0, -1.0, -1.0});
  const PitchPidGains gains{2.0, 1.0, 1.0, 1.0};
  const TransferFunction loop = pitch_pid_open_loop(plant, gains, 1.0);
  // L = 1/(s (s + 1)²) once the common factors are cancelled.
  ASSERT_EQ(loop.num.size(), 1);
  ASSERT_EQ(loop.den.size(), 4);
  EXPECT_NEAR(loop.num(0), 1.0, 1e-5);
  EXPECT_NEAR(loop.den(1), 2.0, 1e-5);
  EXPECT_NEAR(loop.den(2), 1.0, 1e-5);
  EXPECT_NEAR(loop.den(3), 0.0, 1e-12);

  const double r = std::sqrt(31.0 / 108.0);
  const double omega_gc = std::cbrt(0.5 + r) + std::cbrt(0.5 - r);
  ASSERT_NEAR(omega_gc * omega_gc * omega_gc + omega_gc - 1.0, 0.0, 1e-12);
  const model::LoopMargins m = model::loop_margins(loop, 1e-3, 1e3);
  ASSERT_TRUE(m.gain_crossover && m.phase_margin && m.phase_crossover && m.gain_margin);
  EXPECT_NEAR(*m.gain_crossover, omega_gc, 1e-5);
  EXPECT_NEAR(*m.phase_margin, 90.0 - 2.0 * std::atan(omega_gc) * kDegPerRadian, 1e-3);
  EXPECT_NEAR(*m.phase_margin, 21.3864, 1e-3);
  EXPECT_NEAR(*m.phase_crossover, 1.0, 1e-5);
  EXPECT_NEAR(*m.gain_margin, 20.0 * std::log10(2.0), 1e-4);
}

TEST(PidLoops, DoublingTheGainEatsTheGainMargin) {
  // The same loop with every PID gain doubled: L = 2/(s (s + 1)²), so the phase crossover stays at
  // 1 rad/s and the gain margin drops by 20 log10 2 to exactly 0 dB (the loop is on the edge).
  const TransferFunction plant = TransferFunction::from_zeros_poles(-1.0, {}, {-1.0, -1.0, -1.0});
  const model::LoopMargins m =
      model::loop_margins(pitch_pid_open_loop(plant, {4.0, 2.0, 2.0, 1.0}, 1.0), 1e-3, 1e3);
  ASSERT_TRUE(m.gain_margin && m.phase_crossover);
  EXPECT_NEAR(*m.phase_crossover, 1.0, 1e-5);
  EXPECT_NEAR(*m.gain_margin, 0.0, 1e-4);
  // And the gain schedule scales the gains the same way.
  const model::LoopMargins s =
      model::loop_margins(pitch_pid_open_loop(plant, {2.0, 1.0, 1.0, 2.0}, 1.0), 1e-3, 1e3);
  EXPECT_NEAR(*s.gain_margin, 0.0, 1e-4);
}

TEST(PidLoops, WithoutAPhaseCrossoverTheGainMarginIsInfinite) {
  // G = −1/(s + 1)², K = (s + 1)²/s, no lag: L = 1/s crosses 0 dB at 1 rad/s with 90° of margin
  // and never reaches −180°.
  const TransferFunction plant = TransferFunction::from_zeros_poles(-1.0, {}, {-1.0, -1.0});
  const model::LoopMargins m =
      model::loop_margins(pitch_pid_open_loop(plant, {2.0, 1.0, 1.0, 1.0}, 0.0), 1e-3, 1e3);
  ASSERT_TRUE(m.gain_crossover && m.phase_margin);
  EXPECT_NEAR(*m.gain_crossover, 1.0, 1e-6);
  EXPECT_NEAR(*m.phase_margin, 90.0, 1e-6);
  EXPECT_FALSE(m.phase_crossover);
  EXPECT_FALSE(m.gain_margin);
}

TEST(PidLoops, DepthLoopIsTheFormulaOfItsBlockDiagram) {
  // L_depth = G_z K A C/(1 − K A G_θ) evaluated directly at a few frequencies, for G_θ = −1/(s + 1),
  // G_z = (s + 3)/(s² (s + 2)), a PID with lag, and C = K_pz + K_iz/s.
  const TransferFunction pitch = TransferFunction::from_zeros_poles(-1.0, {}, {-1.0});
  const TransferFunction depth = TransferFunction::from_zeros_poles(1.0, {-3.0}, {0.0, 0.0, -2.0});
  const PitchPidGains g{3.0, 4.0, 0.3, 0.5};
  const DepthPiGains outer{0.06, 5e-4};
  const double lag = 0.1;
  const TransferFunction l = depth_pi_open_loop(pitch, depth, g, outer, lag);
  for (double w : {0.01, 0.1, 1.0, 10.0}) {
    const std::complex<double> s(0.0, w);
    const std::complex<double> k = g.scale * (g.K_p + g.K_d * s + g.K_i / s) / (lag * s + 1.0);
    const std::complex<double> c = outer.K_pz + outer.K_iz / s;
    const std::complex<double> expected = depth.at(s) * k * c / (1.0 - k * pitch.at(s));
    EXPECT_NEAR(std::abs(l.at(s) - expected), 0.0, 1e-9 * std::abs(expected)) << w;
  }
}

}  // namespace
}  // namespace divesim::control
