// The strip charts as a picture that is redrawn only when what they show changes: a new telemetry
// sample, another run, another choice of signals or size. Between samples (10 Hz output against 30+
// frames/s) every frame reuses the last picture with one framebuffer copy, instead of tessellating and
// rasterising four charts of anti-aliased lines again on llvmpipe. Faster than real time samples come
// every frame; new samples alone then redraw the charts at most kMaxSampleRedraws_hz times per wall
// second (a redraw costs about a third of a frame), while the 3D view keeps the full frame rate.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "gui/strip_charts.hpp"
#include "render/framebuffer.hpp"
#include "render/imgui_layer.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::gui {

class StripChartView {
 public:
  static constexpr double kMaxSampleRedraws_hz = 15.0;

  // Needs a current GL context; keeps the ImGui context that is current (its own is separate).
  StripChartView();

  // Redraws the picture (width x height px) when its content differs from the last one; run: a number
  // that changes whenever the telemetry belongs to a new run. True when it was redrawn.
  // wall_s: the wall clock [s], for the cap on redraws for new samples only; latest: no cap (the frame
  // is about to be saved as a screenshot and must show the run as it is).
  bool update(const telemetry::Telemetry& telemetry, std::size_t run, const StripChartOptions& options,
              int width, int height, double wall_s, bool latest = false);
  // Copies the picture into the bound draw framebuffer with its bottom-left corner at (x, y).
  void blit_to(unsigned target, int x, int y) const;
  // The last picture drawn (nullptr before the first update).
  const render::Framebuffer* picture() const { return picture_.get(); }

 private:
  struct Content {
    std::size_t run = 0, samples = 0;
    double window_s = 0.0;
    std::vector<std::size_t> signals;
    int width = 0, height = 0;
    bool operator==(const Content&) const = default;
  };

  std::unique_ptr<render::ImGuiLayer> layer_;
  std::unique_ptr<render::Framebuffer> picture_;
  Content drawn_;
  double drawn_at_s_ = 0.0;  // wall clock of the last redraw
};

}  // namespace divesim::gui
