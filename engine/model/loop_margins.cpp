#include "model/loop_margins.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace divesim::model {
namespace {

// The root of f in [a, b] (f(a), f(b) of opposite signs), in log omega.
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 80; ++i) {
    const double m = std::sqrt(a * b);
    const double fm = f(m);
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return std::sqrt(a * b);
}

// Changes sign wherever the phase [deg] passes -180 + 180 k; the crossovers of -180 (mod 360) are
// those of them where cos(phase + 180) > 0.
double phase_crossing(double phase_deg) {
  return std::sin((phase_deg + 180.0) * std::numbers::pi / 180.0);
}

}  // namespace

std::vector<double> log_frequencies(double lo, double hi, int n) {
  std::vector<double> w(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double f = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    w[static_cast<std::size_t>(i)] = lo * std::pow(hi / lo, f);
  }
  return w;
}

LoopMargins loop_margins(const TransferFunction& loop, double omega_lo, double omega_hi, int points) {
  LoopMargins m;
  const auto w = log_frequencies(omega_lo, omega_hi, points);
  auto mag = [&](double omega) { return loop.magnitude_db(omega); };
  auto phase = [&](double omega) { return loop.phase_deg(omega); };
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double a = w[i - 1], b = w[i];
    if ((mag(a) < 0) != (mag(b) < 0)) {
      const double wc = bisect(mag, a, b);
      double pm = std::fmod(phase(wc) + 180.0, 360.0);
      if (pm <= -180.0) pm += 360.0;
      if (pm > 180.0) pm -= 360.0;
      if (!m.phase_margin || pm < *m.phase_margin) {
        m.phase_margin = pm;
        m.gain_crossover = wc;
      }
    }
    // A crossing of -180 (mod 360): sin(phase + 180) changes sign there and cos(phase + 180) > 0
    // (the sign change of sin at phase = 0 mod 360 is not a crossover).
    const double pa = phase(a), pb = phase(b);
    if ((phase_crossing(pa) < 0) != (phase_crossing(pb) < 0)) {
      const double wp = bisect([&](double x) { return phase_crossing(phase(x)); }, a, b);
      if (std::cos((phase(wp) + 180.0) * std::numbers::pi / 180.0) > 0) {
        const double gm = -mag(wp);
        if (!m.gain_margin || gm < *m.gain_margin) {
          m.gain_margin = gm;
          m.phase_crossover = wp;
        }
      }
    }
  }
  return m;
}

std::pair<double, double> bode_range(const std::vector<TransferFunction>& tfs) {
  double slow = 1e300, fast = 0.0;
  for (const auto& tf : tfs) {
    for (const auto& roots : {tf.poles(), tf.zeros()}) {
      for (const auto& r : roots) {
        const double a = std::abs(r);
        if (a < 1e-9) continue;
        slow = std::min(slow, a);
        fast = std::max(fast, a);
      }
    }
  }
  if (fast == 0.0) return {1e-2, 1e2};
  return {std::pow(10.0, std::floor(std::log10(slow)) - 1.0),
          std::pow(10.0, std::ceil(std::log10(fast)) + 1.0)};
}

}  // namespace divesim::model
