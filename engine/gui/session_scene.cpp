#include "gui/session_scene.hpp"

#include <algorithm>

#include "render/run_video.hpp"

namespace divesim::gui {

render::SceneOptions scene_options_for(const LiveSession& session) {
  return render::scene_of(session.scenario(), session.simulation().surroundings().environment());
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
