#include "app/scene_setup.hpp"

namespace divesim::app {

double visible_seabed(const scenario::Scenario* scenario) {
  if (scenario == nullptr || !scenario->physics.seabed) return 0.0;
  return scenario->physics.seabed_depth;
}

std::vector<render::SurfaceWave> surface_waves(const world::Environment* environment) {
  std::vector<render::SurfaceWave> waves;
  if (environment == nullptr) return waves;
  for (const world::WaveComponent& c : environment->waves().components()) {
    waves.push_back({c.amplitude, c.omega, c.wavenumber, c.direction, c.phase});
  }
  return waves;
}

}  // namespace divesim::app
