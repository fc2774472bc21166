#include "world/environment.hpp"

#include <cmath>
#include <stdexcept>

namespace divesim::world {

namespace {
HullStations make_hull(const HullStripParams& h, const model::VehicleParams& plant) {
  const double volume = plant.buoyancy() / (plant.water_density * plant.gravity);
  if (h.relative_area.empty()) return uniform_hull(plant.length, volume, h.stations, h.x_center);
  if (static_cast<int>(h.relative_area.size()) != h.stations)
    throw std::invalid_argument("environment: hull.relative_area must have hull.stations entries");
  return shaped_hull(plant.length, volume, h.relative_area, h.x_center);
}

WaveField make_waves(const WaveParams& w, double gravity, Rng& rng) {
  std::vector<WaveComponent> comps;
  for (const RegularWaveParams& r : w.regular)
    comps.push_back(regular_wave(r.amplitude, r.period, r.direction, r.phase, gravity));
  if (w.irregular) {
    const WaveSpectrum spectrum(w.irregular->spectrum);
    const std::vector<WaveComponent> sea = sample_components(spectrum, *w.irregular, rng, gravity);
    comps.insert(comps.end(), sea.begin(), sea.end());
  }
  return WaveField(std::move(comps));
}
}  // namespace

Environment::Environment(const EnvironmentParams& params, const model::VehicleParams& plant, Rng& rng) {
  if (!(plant.gravity > 0.0)) throw std::invalid_argument("environment: plant gravity must be > 0");
  if (params.current) current_.emplace(*params.current, rng);
  waves_ = make_waves(params.waves, plant.gravity, rng);
  if (!waves_.empty()) {
    hull_ = make_hull(params.hull, plant);
    strip_ = {plant.water_density, plant.hydro.X_udot, plant.hydro.Y_vdot, plant.hydro.Z_wdot};
  }
}

void Environment::advance(double dt) {
  if (current_) current_->advance(dt);
}

void Environment::reset() {
  if (current_) current_->reset();
}

model::Flow Environment::current_flow(const model::Vec6& eta) const {
  model::Flow f;
  if (current_) {
    f.current_ned = current_->velocity_ned(eta(2));
    f.current_accel_ned = current_->acceleration_ned(eta(2));
  }
  return f;
}

WaveLoads Environment::wave_loads(const model::Vec6& eta, double t) const {
  return strip_wave_loads(hull_, strip_, waves_, eta, t);
}

model::Flow Environment::with_waves(model::Flow f, const WaveLoads& loads) {
  f.current_ned += loads.velocity_ned;
  f.rotation_body = loads.rotation_body;
  f.external_wrench = loads.wrench_body;
  return f;
}

model::Flow Environment::flow(const model::Vec6& eta, double t) const {
  const model::Flow f = current_flow(eta);
  return waves_.empty() ? f : with_waves(f, wave_loads(eta, t));
}

double Environment::surface_elevation(double x, double y, double t) const {
  return waves_.elevation(x, y, t);
}

}  // namespace divesim::world
