// The water around the vehicle: current plus waves, assembled into the model::Flow the plant steps
// with (docs/environment.md). Construction draws every random quantity (wave phases and frequencies,
// one noise stream per current process) from the generator passed in, so a seed fixes the whole sea.
//
// Per tick: advance(dt) moves the current's Gauss-Markov processes, flow(eta, t) evaluates the water
// for that pose (pure, const).
#pragma once

#include <optional>
#include <vector>

#include "model/types.hpp"
#include "model/vehicle_params.hpp"
#include "world/current.hpp"
#include "world/hull_strips.hpp"
#include "world/wave_field.hpp"

namespace divesim::world {

struct RegularWaveParams {
  double amplitude = 0.5;  // a [m] (H / 2)
  double period = 8.0;     // T [s]
  double direction = 0.0;  // travel direction beta [rad]
  double phase = 0.0;      // [rad]
  bool operator==(const RegularWaveParams&) const = default;
};

struct WaveParams {
  std::vector<RegularWaveParams> regular;       // any number of regular components
  std::optional<IrregularSeaParams> irregular;  // plus one spectrum-based sea
  bool operator==(const WaveParams&) const = default;
};

struct HullStripParams {
  int stations = 10;                  // N
  std::vector<double> relative_area;  // section shape, stern first (size N); empty = uniform hull
  double x_center = 0.0;              // body x of mid-length [m]
  bool operator==(const HullStripParams&) const = default;
};

struct EnvironmentParams {
  std::optional<CurrentParams> current;
  WaveParams waves;
  HullStripParams hull;
  bool operator==(const EnvironmentParams&) const = default;
};

class Environment {
 public:
  // `plant` supplies the hull (length, displaced volume B / (rho g), rho and the added mass X_udot,
  // Y_vdot, Z_wdot) for the strip model and g for the dispersion relation k = w^2 / g, so the sim has
  // one g: pass the perturbed plant parameters, not the controller's.
  Environment(const EnvironmentParams& params, const model::VehicleParams& plant, Rng& rng);

  void advance(double dt);
  void reset();  // current back to its initial state (the sea is a fixed function of time)

  // Current at the CG depth plus the strip-model wave loads and orbital motion.
  model::Flow flow(const model::Vec6& eta, double t) const;
  // The two parts of flow() on their own, for a loop that evaluates the (costly) wave loads less
  // often than the current and holds them in between: flow() == with_waves(current_flow(eta), wave_loads(eta,
  // t)).
  model::Flow current_flow(const model::Vec6& eta) const;  // the current at the CG depth only
  WaveLoads wave_loads(const model::Vec6& eta, double t) const;
  static model::Flow with_waves(model::Flow current, const WaveLoads& loads);
  bool has_waves() const { return !waves_.empty(); }
  // Sea-surface elevation zeta(x, y, t) [m], positive up (for the renderer's surface).
  double surface_elevation(double x, double y, double t) const;

  const WaveField& waves() const { return waves_; }
  const HullStations& hull() const { return hull_; }
  const Current* current() const { return current_ ? &*current_ : nullptr; }

 private:
  std::optional<Current> current_;
  WaveField waves_;
  HullStations hull_;
  StripCoefficients strip_;
};

}  // namespace divesim::world
