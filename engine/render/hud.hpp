// The heads-up display drawn with Dear ImGui into each frame: time, depth and reference, pitch and its
// command, stern plane (commanded and applied), speed, heave rate and thrust; the controller's name, gains
// and internal signals (from Telemetry); strip charts of depth and pitch. Also prints the depth ruler's
// labels that the scene returns. Everything is drawn with draw lists from the current state only, so the
// first frame already looks like every other one (ImGui windows take a frame to size themselves). The
// panels are opaque, square and on whole pixels: the scene fills them before it draws (HudLayout), which
// spares shading the ~45 % of a frame they cover, and ImGui draws only their outlines and contents.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "render/fleet.hpp"
#include "render/scene_renderer.hpp"
#include "render/timeline.hpp"

namespace divesim::render {

namespace testing {
struct RenderHooks;  // tests/unit/render/render_hooks.hpp
}

struct HudOptions {
  double chart_window_s = 120;  // sim seconds shown by the strip charts
};

// Where the HUD's panels are in one frame. They are opaque: FrameRenderer has the scene fill them first,
// so nothing behind them is shaded.
struct HudLayout {
  std::optional<PixelRect> state, control, warning, depth_chart, pitch_chart;
  // The strip charts sit in one panel across the bottom of the frame, which the scene never touches.
  std::optional<PixelRect> chart_strip;
  // A comparison's (Fleet) panels instead of state and control: every vehicle's state in its colour,
  // and from Fleet::results_from_t on the table of their step-response figures.
  std::optional<PixelRect> comparison, results;
  std::vector<OpaquePanel> opaque_panels() const;  // those present, in the panel colour
};

class Hud {
 public:
  // Font sizes scale with the frame height (15 px at 720p).
  explicit Hud(int frame_height);
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;

  // The panels for this state (the warning of a run stopped early shows on its last frame only).
  HudLayout layout(const Timeline& timeline, const telemetry::Sample& now, int width, int height) const;
  // Draws the panels' contents into the bound framebuffer, over the panels the scene filled; ruler labels
  // that a panel would cover are left out, like the ruler behind it. dt: video seconds per frame (ImGui's
  // clock; nothing depends on it).
  void draw(const Timeline& timeline, const telemetry::Sample& now, const std::vector<ScreenLabel>& labels,
            const HudLayout& layout, const HudOptions& options, int width, int height, float dt);

  // The same for several runs at sim time t: the comparison panel (and the results table at the end) and
  // charts with one depth and one pitch curve per run in its colour.
  HudLayout layout(const Fleet& fleet, double t, int width, int height) const;
  void draw(const Fleet& fleet, double t, const std::vector<ScreenLabel>& labels, const HudLayout& layout,
            const HudOptions& options, int width, int height, float dt);

 private:
  // What only tests and benchmarks change, through testing::RenderHooks: parts of the HUD left out, and
  // the reference way of drawing that the cache is compared with.
  struct Variant {
    bool panels = true;  // the text panels
    bool charts = true;  // the strip charts
    bool cache_fixed_layer =
        true;  // false: the fixed layer drawn into every frame, the same pixels at more cost
  };
  friend struct testing::RenderHooks;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  Variant variant_;
  std::size_t fixed_layer_draws_ = 0;  // how many times the fixed layer was rasterised into its cache
};

}  // namespace divesim::render
