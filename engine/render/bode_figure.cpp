#include "render/bode_figure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/figure_grid.hpp"

namespace divesim::render {
namespace {

// Okabe-Ito, one per curve.
const ImU32 kColours[] = {IM_COL32(0, 114, 178, 255), IM_COL32(213, 94, 0, 255),
                          IM_COL32(0, 158, 115, 255), IM_COL32(204, 121, 167, 255),
                          IM_COL32(230, 159, 0, 255), IM_COL32(86, 180, 233, 255)};

std::vector<double> log10_of(const std::vector<double>& v) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [](double x) { return std::log10(x); });
  return out;
}

}  // namespace

std::vector<ChartFrame> write_bode_figure(const BodeFigure& figure, const std::filesystem::path& file) {
  if (figure.columns.empty()) throw std::invalid_argument("a Bode figure needs a column");
  FigureGrid grid;
  grid.title = figure.title;
  grid.caption = figure.caption;
  grid.columns = static_cast<int>(figure.columns.size());
  grid.width = 900 * grid.columns;
  grid.height = 1100;
  const double lo = std::log10(figure.omega_lo), hi = std::log10(figure.omega_hi);
  std::vector<ChartSpec> magnitude, phase;
  for (const BodeColumn& column : figure.columns) {
    ChartSpec m, p;
    m.title = column.title + ": magnitude";
    p.title = column.title + ": phase";
    m.x = {"frequency \xCF\x89 [rad/s]", lo, hi, false, 6, true};
    p.x = m.x;
    m.y.label = "|G(j\xCF\x89)| [dB]";
    p.y.label = "phase of G(j\xCF\x89) [\xC2\xB0]";
    // The phase axis in steps of 45 degrees over the curves' range.
    ValueRange pr, mr;
    for (std::size_t i = 0; i < column.curves.size(); ++i) {
      const BodeCurve& c = column.curves[i];
      const ImU32 colour = kColours[i % std::size(kColours)];
      const auto x = log10_of(c.omega);
      m.series.push_back({x, c.magnitude_db, colour, 2.2F, c.dashed, c.label});
      p.series.push_back({x, c.phase_deg, colour, 2.2F, c.dashed, c.label});
      for (double v : c.phase_deg) pr.add(v);
      for (double v : c.magnitude_db) mr.add(v);
    }
    if (pr.valid()) {
      p.y.min = 45.0 * std::floor(pr.lo / 45.0);
      p.y.max = 45.0 * std::ceil(pr.hi / 45.0);
    }
    // A magnitude range no wider than 200 dB (a near-cancelled zero would squash the rest).
    if (mr.valid() && mr.hi - mr.lo > 200.0) m.y.min = mr.hi - 200.0;
    // 0 dB and -180 deg: where the margins are read.
    m.series.push_back({{lo, hi}, {0.0, 0.0}, IM_COL32(90, 90, 90, 255), 1.2F, true, ""});
    if (pr.valid() && pr.lo <= -180.0 && pr.hi >= -180.0)
      p.series.push_back({{lo, hi}, {-180.0, -180.0}, IM_COL32(90, 90, 90, 255), 1.2F, true, ""});
    for (const BodeMarker& mk : column.markers) {
      const ImU32 colour = kColours[mk.curve % std::size(kColours)];
      const double x = std::log10(mk.omega);
      m.series.push_back({{x, x}, {-1e6, 1e6}, colour, 1.4F, true, mk.label});
      p.series.push_back({{x, x}, {-1e6, 1e6}, colour, 1.4F, true, ""});
    }
    // The marker lines span everything: the y ranges come from the curves only.
    if (mr.valid()) {
      const double top = mr.hi + 0.05 * std::max(mr.hi - mr.lo, 1.0);
      m.y.max = std::max(top, 5.0);
      if (!m.y.min) m.y.min = std::min(mr.lo - 0.05 * std::max(mr.hi - mr.lo, 1.0), -5.0);
    }
    if (!pr.valid()) p.y.min = -180.0, p.y.max = 0.0;
    p.legend = false;
    magnitude.push_back(std::move(m));
    phase.push_back(std::move(p));
  }
  for (auto& m : magnitude) grid.panels.push_back(std::move(m));
  for (auto& p : phase) grid.panels.push_back(std::move(p));
  return write_figure_grid(grid, file);
}

}  // namespace divesim::render
