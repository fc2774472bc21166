// The figures of a comparison (`divesim compare --render`): one PNG per quantity with every run's curve
// overlaid, one colour per controller (Okabe-Ito, as the run's own figures) and the reference dashed in
// black: compare_depth.png, compare_pitch.png, compare_stern_plane.png, compare_heave_rate.png and
// compare_speed.png. Drawn with figure_grid (the project's chart code). Needs a current GL context with
// the loader filled.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/chart.hpp"
#include "telemetry/telemetry.hpp"

namespace divesim::render {

struct ComparedRun {
  std::string label;  // the controller's name
  const telemetry::Telemetry* telemetry = nullptr;
};

struct ComparisonFigure {
  std::filesystem::path file;
  ChartFrame panel;                // where the data is drawn, to find a curve's pixels
  std::vector<ImU32> run_colours;  // each run's curve colour, in run order
};

// The k-th run's curve colour in the comparison figures.
ImU32 comparison_colour(std::size_t k);

// Writes the figures into dir (atomically, as every figure) and returns them. Throws sim::OutputError
// when a file cannot be written, std::invalid_argument without runs.
std::vector<ComparisonFigure> write_comparison_figures(const std::vector<ComparedRun>& runs,
                                                       const std::filesystem::path& dir);

}  // namespace divesim::render
