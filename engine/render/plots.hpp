// The thesis' figure set for every run, as PNG files an engineer can put in a talk: depth vs reference,
// pitch vs command, heave rate, stern plane (commanded and applied), rudder (when used), surge speed, the
// x-z and x-y trajectories, the controller's internal signals (adaptive parameters etc.) when present,
// and for a fuzzy depth loop its rule table shaded by each rule's mean firing (rules.png, rule_map.hpp).
// Drawn with the same chart code as the HUD (ImGui draw lists, DejaVu Sans) on the current GL context.
#pragma once

#include <filesystem>
#include <vector>

#include "telemetry/telemetry.hpp"

namespace divesim::render {

struct PlotOptions {
  int width = 1600;
  int height = 900;
  int signals_per_figure = 4;  // controller signals are stacked, this many per figure
};

// Writes the figures into dir (created if needed) and returns their paths. Needs a current GL context
// with the loader filled. Throws sim::OutputError when a file cannot be written.
std::vector<std::filesystem::path> write_plots(const telemetry::Telemetry& telemetry,
                                               const std::filesystem::path& dir,
                                               const PlotOptions& options = {});

}  // namespace divesim::render
