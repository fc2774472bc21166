// What the rendered scene takes from a scenario, for `divesim render` and `divesim compare --render`
// (graphics module): its seabed and the physics' wave components.
#pragma once

#include <vector>

#include "render/wave_surface.hpp"
#include "scenario/scenario.hpp"
#include "world/environment.hpp"

namespace divesim::app {

// The scenario's seabed for the scene (which draws a visual floor instead when it is too deep to be seen).
double visible_seabed(const scenario::Scenario* scenario);

// The physics' wave components for the rendered surface (none in still water).
std::vector<render::SurfaceWave> surface_waves(const world::Environment* environment);

}  // namespace divesim::app
