// The envelope figures of a Monte Carlo sweep (docs/sweeps.md): envelope_depth.png and
// envelope_pitch.png, one panel per manoeuvre (rows) and controller (columns). Each panel pools the
// controller's runs of that manoeuvre over every disturbance and sample and shows, against time, the
// min-max band, the 5-95 % band, the median and the depth reference: where every run went and where
// nine in ten went. Rows share their y axis so controllers compare at a glance. Needs a current GL
// context with the loader filled.
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "render/chart.hpp"
#include "sweep/plan.hpp"
#include "sweep/run.hpp"
#include "sweep/summary.hpp"

namespace divesim::render {

// The bands of one controller on one manoeuvre, over all its runs of every disturbance (the same
// statistics as envelopes.csv, whose rows are per disturbance).
sweep::Envelope controller_envelope(const sweep::SweepPlan& plan, std::span<const sweep::RunRecord> records,
                                    std::size_t controller, std::size_t manoeuvre);

struct EnvelopeFigure {
  std::filesystem::path file;
  std::vector<ChartFrame> panels;  // row-major: panel manoeuvre * controllers + controller
};

// Writes DIR/envelope_depth.png and DIR/envelope_pitch.png (atomically) from all of a sweep's
// records. Throws sim::OutputError when a file cannot be written.
std::vector<EnvelopeFigure> write_envelope_figures(const sweep::SweepPlan& plan,
                                                   std::span<const sweep::RunRecord> records,
                                                   const std::filesystem::path& dir);

}  // namespace divesim::render
