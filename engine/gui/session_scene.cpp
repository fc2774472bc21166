#include "gui/session_scene.hpp"

#include <algorithm>

#include "world/environment.hpp"

namespace divesim::gui {

render::SceneOptions scene_options_for(const LiveSession& session) {
  const scenario::Scenario& s = session.scenario();
  render::SceneOptions o;
  o.seabed_depth_m = s.physics.seabed ? s.physics.seabed_depth : 0.0;
  o.vehicle_shape = s.vehicle.shape;
  if (const world::Environment* environment = session.simulation().surroundings().environment()) {
    for (const world::WaveComponent& c : environment->waves().components())
      o.waves.push_back({c.amplitude, c.omega, c.wavenumber, c.direction, c.phase});
  }
  return o;
}

bool same_surroundings(const render::SceneOptions& a, const render::SceneOptions& b) {
  const auto same_wave = [](const render::SurfaceWave& p, const render::SurfaceWave& q) {
    return p.amplitude == q.amplitude && p.omega == q.omega && p.wavenumber == q.wavenumber &&
           p.direction == q.direction && p.phase == q.phase;
  };
  return a.seabed_depth_m == b.seabed_depth_m && a.vehicle_shape == b.vehicle_shape &&
         std::equal(a.waves.begin(), a.waves.end(), b.waves.begin(), b.waves.end(), same_wave);
}

}  // namespace divesim::gui
