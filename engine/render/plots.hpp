// The thesis' figure set for every run, as PNG files an engineer can put in a talk: depth vs reference,
// pitch vs command, heave rate, stern plane (commanded and applied), rudder (when used), surge speed, the
// x-z and x-y trajectories, the controller's internal signals (adaptive parameters etc.) when present,
// and for a fuzzy depth loop its rule table shaded by each rule's mean firing (rules.png, rule_map.hpp).
// Drawn with the same chart code as the HUD (ImGui draw lists, DejaVu Sans) on the current GL context.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "telemetry/telemetry.hpp"

namespace divesim::render {

struct PlotOptions {
  int width = 1600;
  int height = 900;
  int signals_per_figure = 4;  // controller signals are stacked, this many per figure
};

// A page of controller signals: its file, the title over its first chart, the signals it stacks
// (indices into Telemetry::signal_names).
struct SignalPage {
  std::string file;
  std::string title;
  std::vector<std::size_t> signals;
};

// At most two pages of per_page signals: the ones the controller declares as explaining it
// (Telemetry::explaining_signals, in that order), else the first recorded ones that are neither rule
// firings (rules.png shows those) nor flags. No page when there is no signal.
std::vector<SignalPage> controller_signal_pages(const telemetry::Telemetry& t, int per_page);

// Writes the figures into dir (created if needed) and returns their paths. Needs a current GL context
// with the loader filled. Throws sim::OutputError when a file cannot be written.
std::vector<std::filesystem::path> write_plots(const telemetry::Telemetry& telemetry,
                                               const std::filesystem::path& dir,
                                               const PlotOptions& options = {});

}  // namespace divesim::render
