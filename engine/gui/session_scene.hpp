// What the 3D view (and a Video) draws around the live run: the seabed and the sea surface with the
// physics' own wave components, as `divesim render` draws them. Switching the environment off calms
// the surface as it calms the physics.
#pragma once

#include "gui/live_session.hpp"
#include "render/scene_renderer.hpp"

namespace divesim::gui {

render::SceneOptions scene_options_for(const LiveSession& session);

// Whether two scenes draw the same seabed and sea (a new run needs a new scene only when not).
bool same_surroundings(const render::SceneOptions& a, const render::SceneOptions& b);

}  // namespace divesim::gui
