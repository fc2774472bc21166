#include "render/run_video.hpp"

#include "sim/surroundings.hpp"

namespace divesim::render {

SceneOptions scene_of(const scenario::Scenario& scenario, const world::Environment* environment) {
  SceneOptions scene;
  scene.vehicle_shape = scenario.vehicle.shape;
  if (scenario.physics.seabed) scene.seabed_depth_m = scenario.physics.seabed_depth;
  if (environment != nullptr) {
    for (const world::WaveComponent& c : environment->waves().components())
      scene.waves.push_back({c.amplitude, c.omega, c.wavenumber, c.direction, c.phase});
  }
  return scene;
}

SceneOptions run_scene(const scenario::Scenario* scenario) {
  if (scenario == nullptr) return {};  // INFANTE's hull, calm sea, visual floor
  // The environment a run of the scenario builds: its wave components drawn from the scenario's seed.
  const sim::Surroundings surroundings(*scenario, sim::plant_parameters(*scenario));
  return scene_of(*scenario, surroundings.environment());
}

DiveVideoJob run_video_job(const scenario::Scenario* scenario) {
  DiveVideoJob job;
  job.frame.scene = run_scene(scenario);
  return job;
}

}  // namespace divesim::render
