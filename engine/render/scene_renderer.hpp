// Draws the underwater scene for one state: open water, textured seabed, the surface from below, the
// vehicle with its moving fins and propellers, the trajectory trail, the depth reference (a translucent
// plane plus a line, so it reads in the side view too) and a depth ruler. Its tick labels are returned as
// screen positions for the overlay pass to print.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/hull_shape.hpp"
#include "render/camera.hpp"
#include "render/pixel_rect.hpp"
#include "render/seabed_rings.hpp"
#include "render/timeline.hpp"
#include "render/wave_surface.hpp"

namespace divesim::render {

namespace testing {
struct RenderHooks;  // tests/unit/render/render_hooks.hpp
}

struct SceneOptions {
  // The scenario's seabed [m]. Drawn there when within 40 m of the run's deepest point; otherwise (or when
  // <= 0) a visual floor 12 m below the deepest point (at least 25 m) keeps the underwater look.
  double seabed_depth_m = 0.0;
  // The scenario's wave components (the physics' field); empty: a calm, level surface.
  std::vector<SurfaceWave> waves;
  SeabedDetail seabed_detail;  // where the seabed's texture gives way to its mean colour
  // The vehicle's shape (a build-up vehicle's [shape]); none: the INFANTE model (render/hull_mesh.hpp).
  std::optional<model::HullShape> vehicle_shape;
};

// A rectangle of the frame in whole pixels, top-left origin (ImGui's).

// Part of the frame an opaque overlay (a HUD panel) covers. The scene fills it with the colour and keeps
// everything behind it out of the depth test: on a CPU rasterizer, shading is what a frame costs, and the
// HUD covers ~45 % of a 720p frame.
struct OpaquePanel {
  PixelRect rect;
  Eigen::Vector3f colour;  // RGB in [0, 1], as glClearColor takes it
};

// Fills each panel of the bound framebuffer (frame_height rows) with its colour and the nearest depth.
void fill_panels(const std::vector<OpaquePanel>& panels, int frame_height);

// One of several vehicles drawn in the same water (SceneInput::fleet).
struct SceneVehicle {
  const Timeline* timeline = nullptr;                // its run: the trail
  telemetry::Sample now;                             // its interpolated state
  double propeller_angle = 0.0;                      // [rad]
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // drawn this far from where it is (NED [m])
  Eigen::Vector3f paint = Eigen::Vector3f::Ones();   // the hull's colour (RGB in [0, 1]), also its trail's
  std::string label;                                 // printed above it, in its paint
};

struct SceneInput {
  const Timeline* timeline = nullptr;
  telemetry::Sample now;         // the interpolated state to draw
  double propeller_angle = 0.0;  // [rad]
  CameraPose camera;
  double animation_time_s = 0.0;    // drives caustics and ripples
  int width = 0, height = 0;        // [px]
  std::vector<OpaquePanel> panels;  // filled first; nothing behind them is drawn
  // The frame outside the panels as disjoint rectangles (uncovered_area; empty: the whole frame). The
  // scene is scissored to their bounding box, so llvmpipe skips the chart strip's tiles, where a panel's
  // nearest depth only fails the depth test block by block; the calm surface and open water, three large
  // triangles that reach into the top panels, are drawn once per rectangle. Not the seabed, reference and
  // wave grids: setting up their hundreds or thousands of triangles once per rectangle costs what it saves or
  // more. The same pixels either way.
  std::vector<PixelRect> open_areas;
  // Several vehicles instead of the one of timeline, now and propeller_angle (which then describe the
  // first of them: the reference, the waves' time): each with its paint, trail, label and mark on the
  // ruler. The reference sheet and the surface are centred on the vehicles' mean position.
  std::vector<SceneVehicle> fleet;
};

struct ScreenLabel {
  Eigen::Vector2f pixel;  // top-left origin, like ImGui
  std::string text;
  Eigen::Vector4f colour;
};

class SceneRenderer {
 public:
  explicit SceneRenderer(const SceneOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws into the bound framebuffer (its viewport already set) and returns the ruler's labels.
  std::vector<ScreenLabel> draw(const SceneInput& input);

 private:
  // What only tests and benchmarks change, through testing::RenderHooks: parts of the scene left out, and
  // the reference ways of drawing that the shipped ones are compared with.
  struct Variant {
    bool vehicle = true;
    bool trail = true;
    bool reference = true;
    bool ruler = true;
    bool open_water_band = true;  // false: open water over the whole screen, as off the band's conditions
    bool flat_far_part = true;    // false: the far seabed with the textured shader too (SeabedDetail)
  };
  friend struct testing::RenderHooks;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  Variant variant_;
  bool drew_open_water_band_ = false;  // the last frame drew open water on the band only
};

}  // namespace divesim::render
