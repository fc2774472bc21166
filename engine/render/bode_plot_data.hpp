// What a Bode figure shows (render/bode_figure.hpp), as plain data: the divesim executable fills it
// (`divesim linearize`) and hands it to the graphics module, so this header needs only the standard
// library.
#pragma once

#include <string>
#include <vector>

namespace divesim::render {

struct BodeCurve {
  std::string label;
  std::vector<double> omega;         // [rad/s], increasing, > 0
  std::vector<double> magnitude_db;  // 20 log10 |G(j omega)|
  std::vector<double> phase_deg;     // continuous (not wrapped)
  bool dashed = false;
};

// A vertical line at a frequency (a crossover), in the colour of the curve it belongs to.
struct BodeMarker {
  std::string label;
  double omega = 1.0;     // [rad/s]
  std::size_t curve = 0;  // index into BodeColumn::curves
};

// One column of the figure: magnitude above, phase below, same frequency axis.
struct BodeColumn {
  std::string title;
  std::vector<BodeCurve> curves;
  std::vector<BodeMarker> markers;
};

struct BodeFigure {
  std::string title;
  std::string caption;
  std::vector<BodeColumn> columns;         // one or two
  double omega_lo = 1e-3, omega_hi = 1e2;  // [rad/s]
};

}  // namespace divesim::render
