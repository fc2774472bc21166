// What `divesim render` draws around a run, in one place for the command and the snapshot goldens: the
// scenario's seabed and the sea surface moved by the physics' own wave components (the same phases for
// the same seed). Library divesim_run_video, on the renderer and the simulation (which builds the waves),
// so the renderer itself stays free of the simulation.
#pragma once

#include "render/dive_video.hpp"
#include "render/scene_renderer.hpp"
#include "scenario/scenario.hpp"
#include "world/environment.hpp"

namespace divesim::render {

// The scene of a run of scenario: its vehicle's hull shape, its seabed when it has one (else the scene's
// visual floor) and the waves of its [environment] (none in still water). nullptr, a replay without its
// scenario: a calm, level surface over the visual floor.
SceneOptions run_scene(const scenario::Scenario* scenario);
// The same from the environment a run of scenario already built (nullptr: still water); the GUI's
// live session passes its own, which follows the environment switch.
SceneOptions scene_of(const scenario::Scenario& scenario, const world::Environment* environment);

// The video job `divesim render` starts from for a run of scenario: run_scene's scene, and otherwise
// DiveVideoJob's defaults (1280x720, 30 fps, the whole run at default_video_speed, chase camera; no
// output). The caller sets what the user asked for and where it goes; the span, speed, cameras and
// video clock are then render_dive_video's (and render_video_frame's, for single frames).
DiveVideoJob run_video_job(const scenario::Scenario* scenario);

}  // namespace divesim::render
