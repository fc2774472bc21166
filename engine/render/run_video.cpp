#include "render/run_video.hpp"

#include "sim/surroundings.hpp"
#include "world/environment.hpp"

namespace divesim::render {

SceneOptions run_scene(const scenario::Scenario* scenario) {
  SceneOptions scene;
  if (scenario == nullptr) return scene;  // INFANTE's hull, calm sea, visual floor
  scene.vehicle_shape = scenario->vehicle.shape;
  if (scenario->physics.seabed) scene.seabed_depth_m = scenario->physics.seabed_depth;
  // The environment a run of the scenario builds: its wave components drawn from the scenario's seed.
  const sim::Surroundings surroundings(*scenario, sim::plant_parameters(*scenario));
  if (const world::Environment* environment = surroundings.environment()) {
    for (const world::WaveComponent& c : environment->waves().components())
      scene.waves.push_back({c.amplitude, c.omega, c.wavenumber, c.direction, c.phase});
  }
  return scene;
}

DiveVideoJob run_video_job(const scenario::Scenario* scenario) {
  DiveVideoJob job;
  job.frame.scene = run_scene(scenario);
  return job;
}

}  // namespace divesim::render
