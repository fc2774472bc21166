// Linear (Airy) deep-water waves as a sum of long-crested components (docs/model.md §5):
//   k = w^2 / g,  chi = k (x cos(beta) + y sin(beta)) - w t + phase,
//   elevation zeta = a cos(chi)                     (positive UP: the surface is at NED z = -zeta)
//   horizontal u_w = a w e^{-k z} cos(chi)          (along the propagation direction beta)
//   vertical   w_w = -a w e^{-k z} sin(chi)         (positive DOWN, NED)
//   du_w/dt = a w^2 e^{-k z} sin(chi),  dw_w/dt = a w^2 e^{-k z} cos(chi).
// beta is the direction the waves travel toward, from north, positive toward east. Points are
// evaluated where they are (NED), so a moving hull sees the encounter frequency
// w_e = w - k U cos(psi - beta) without being told its speed.
#pragma once

#include <span>
#include <vector>

#include "model/types.hpp"
#include "world/random.hpp"
#include "world/wave_spectrum.hpp"

namespace divesim::world {

inline constexpr double kStandardGravity = 9.80665;  // [m/s^2]

struct WaveComponent {
  double amplitude = 0.0;   // a [m]
  double omega = 0.0;       // w [rad/s]
  double wavenumber = 0.0;  // k = w^2 / g [rad/m]
  double direction = 0.0;   // beta [rad]
  double phase = 0.0;       // [rad]
};

// One regular wave of amplitude a [m] and period T [s].
WaveComponent regular_wave(double amplitude, double period, double direction, double phase,
                           double gravity = kStandardGravity);

struct IrregularSeaParams {
  SpectrumParams spectrum;
  double direction = 0.0;         // beta of the long-crested sea [rad]
  int components = 100;           // number of frequencies
  double omega_min_factor = 0.5;  // band [factor * w_p]; PM holds < 1e-8 of m0 below 0.5 w_p
  double omega_max_factor = 4.0;  // and 0.5 % above 4 w_p (the hull filters those waves anyway)
  bool operator==(const IrregularSeaParams&) const = default;
};

void validate(const IrregularSeaParams& p);

// Components a_i = sqrt(2 S(w_i) dw) on `components` equal bins of the band. Each w_i is drawn
// uniformly inside its bin (so the sea does not repeat with period 2 pi / dw) and each phase uniformly
// in [0, 2 pi), both from `rng`.
std::vector<WaveComponent> sample_components(const WaveSpectrum& spectrum, const IrregularSeaParams& p,
                                             Rng& rng, double gravity = kStandardGravity);

struct WaterMotion {
  model::Vec3 velocity_ned = model::Vec3::Zero();      // orbital velocity [m/s]
  model::Vec3 acceleration_ned = model::Vec3::Zero();  // its local time derivative [m/s^2]
  double elevation = 0.0;  // zeta above the point's (x, y) [m], from the same phases (one pass)
};

class WaveField {
 public:
  WaveField() = default;
  explicit WaveField(std::vector<WaveComponent> components);

  const std::vector<WaveComponent>& components() const { return components_; }
  bool empty() const { return components_.empty(); }

  double elevation(double x, double y, double t) const;  // zeta [m], positive up
  // Orbital motion at a point below the surface, and the elevation above it. Above the mean level (z < 0,
  // under a crest) the attenuation is held at its z = 0 value (constant extrapolation) instead of growing as
  // e^{-kz}.
  WaterMotion motion(const model::Vec3& p_ned, double t) const;
  // The same at out.size() equally spaced points p0 + j * step (the stations of a hull), several
  // times cheaper: along a line each component's phase and attenuation are geometric sequences, so
  // one sin/cos pair and one exp per component serve every point (a complex rotation per point
  // instead). Agrees with motion() to rounding (~1e-15 relative over 10 points).
  void motion_along(const model::Vec3& p0, const model::Vec3& step, double t,
                    std::span<WaterMotion> out) const;
  // Elevation variance sum a_i^2 / 2 [m^2] (= m0 of the sampled sea).
  double variance() const;

 private:
  // Per component, precomputed once: the direction's cosine and sine (the hot loop then needs one
  // sin/cos pair and one exp per component and point).
  struct Direction {
    double c, s;
  };
  std::vector<WaveComponent> components_;
  std::vector<Direction> directions_;
};

}  // namespace divesim::world
