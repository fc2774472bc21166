// The live strip charts under the 3D view: depth and reference, pitch and command, stern plane
// (commanded and applied), and the controller's internal signals the user picked. Drawn with the
// renderer's chart code (render/chart.hpp), the same that draws the video HUD and the PNG figures.
#pragma once

#include <imgui.h>

#include <cstddef>
#include <vector>

#include "render/imgui_layer.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::gui {

struct StripChartOptions {
  double window_s = 60.0;            // time span shown, ending now
  std::vector<std::size_t> signals;  // indices into Telemetry::signal_names
};

// Four charts in a 2 x 2 grid filling [min, max] of the list's window.
void draw_strip_charts(ImDrawList* list, ImVec2 min, ImVec2 max, const telemetry::Telemetry& telemetry,
                       const StripChartOptions& options, const render::Fonts& fonts);

}  // namespace divesim::gui
