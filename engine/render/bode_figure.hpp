// A Bode figure (`divesim linearize`): per column, magnitude [dB] over phase [deg] against frequency
// on a decade axis, one curve per transfer function, crossovers as vertical lines. The same chart
// code as every figure. Needs a current GL context with the loader filled.
#pragma once

#include <filesystem>
#include <vector>

#include "render/bode_plot_data.hpp"
#include "render/chart.hpp"

namespace divesim::render {

// Writes the PNG (atomically) and returns the panels' frames, row-major (magnitudes, then phases).
// Throws sim::OutputError when the file cannot be written, std::invalid_argument without columns.
std::vector<ChartFrame> write_bode_figure(const BodeFigure& figure, const std::filesystem::path& file);

}  // namespace divesim::render
