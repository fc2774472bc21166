// The sea surface displaced by the scenario's waves, the same field the physics uses: the simulation's
// linear (Airy) components, zeta(x, y, t) = sum a cos(k (x cos(beta) + y sin(beta)) - w t + phase)
// (engine/sim/env/wave_field.hpp), handed over as plain numbers so the renderer stays free of the sim.
//
// The mesh is a grid centred on the vehicle whose spacing grows with the square of the distance (fine
// where the camera looks, coarse where the fog has taken over), recomputed on the CPU every frame. On a
// grid x_i, y_j every component's phasor e^{i chi} is e^{i k cos(beta) x_i} e^{i k sin(beta) y_j}
// e^{i (phase - w t)}: one sin/cos pair per component and grid line instead of one per point.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/indexed_triangles.hpp"

namespace divesim::render {

struct SurfaceWave {
  double amplitude = 0.0;   // a [m]
  double omega = 0.0;       // w [rad/s]
  double wavenumber = 0.0;  // k [rad/m]
  double direction = 0.0;   // beta: travel direction from north toward east [rad]
  double phase = 0.0;       // [rad]
};

// Elevation (positive up) and its slopes at every point of the grid xs x ys (row-major, y outer).
struct WaveSample {
  std::vector<double> elevation, slope_x, slope_y;  // zeta [m], d zeta / dx, d zeta / dy
};
WaveSample sample_waves(const std::vector<SurfaceWave>& waves, const std::vector<double>& xs,
                        const std::vector<double>& ys, double t);

// Grid coordinates about a centre: n + 1 values in [centre - half, centre + half], spaced as
// centre + half * s |s| for s evenly spaced in [-1, 1].
std::vector<double> wave_grid_axis(double centre, double half_size, int cells);
// Element indices of an n x n vertex grid stored row by row: two triangles (a b d, a d c) per cell.
std::vector<std::uint32_t> grid_cell_indices(std::size_t n);

class WaveSurface {
 public:
  // Needs a current GL context. cells per side of the grid, half_size [m].
  WaveSurface(std::vector<SurfaceWave> waves, double half_size, int cells);

  // Recomputes the mesh around (x, y) NED at sim time t and draws it (attribute 0: NED position with
  // z = -zeta, 1: unit normal pointing down into the water).
  void draw(double centre_x, double centre_y, double t);

 private:
  std::vector<SurfaceWave> waves_;
  double half_size_;
  int cells_;
  std::vector<float> vertices_;  // interleaved position, normal
  IndexedTriangles triangles_;
};

}  // namespace divesim::render
