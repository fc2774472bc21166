#include "render/wave_surface.hpp"

#include <cmath>
#include <complex>
#include <cstdint>

namespace divesim::render {

std::vector<double> wave_grid_axis(double centre, double half_size, int cells) {
  std::vector<double> axis;
  axis.reserve(static_cast<std::size_t>(cells) + 1);
  for (int i = 0; i <= cells; ++i) {
    const double s = -1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(cells);
    axis.push_back(centre + half_size * s * std::abs(s));
  }
  return axis;
}

WaveSample sample_waves(const std::vector<SurfaceWave>& waves, const std::vector<double>& xs,
                        const std::vector<double>& ys, double t) {
  const std::size_t nx = xs.size(), ny = ys.size();
  WaveSample out;
  out.elevation.assign(nx * ny, 0.0);
  out.slope_x.assign(nx * ny, 0.0);
  out.slope_y.assign(nx * ny, 0.0);
  std::vector<std::complex<double>> along_x(nx);
  for (const SurfaceWave& w : waves) {
    const double kx = w.wavenumber * std::cos(w.direction), ky = w.wavenumber * std::sin(w.direction);
    const std::complex<double> start = std::polar(1.0, w.phase - w.omega * t);
    for (std::size_t i = 0; i < nx; ++i) along_x[i] = std::polar(1.0, kx * xs[i]);
    for (std::size_t j = 0; j < ny; ++j) {
      const std::complex<double> row = start * std::polar(1.0, ky * ys[j]);
      double* zeta = &out.elevation[j * nx];
      double* sx = &out.slope_x[j * nx];
      double* sy = &out.slope_y[j * nx];
      for (std::size_t i = 0; i < nx; ++i) {
        const std::complex<double> phasor = row * along_x[i];  // e^{i chi}
        zeta[i] += w.amplitude * phasor.real();                // a cos(chi)
        const double s = -w.amplitude * phasor.imag();         // d(a cos chi)/d chi = -a sin(chi)
        sx[i] += s * kx;
        sy[i] += s * ky;
      }
    }
  }
  return out;
}

std::vector<std::uint32_t> grid_cell_indices(std::size_t n) {
  std::vector<std::uint32_t> indices;
  if (n < 2) return indices;
  indices.reserve((n - 1) * (n - 1) * 6);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const auto a = static_cast<std::uint32_t>(j * n + i), b = a + 1, c = a + static_cast<std::uint32_t>(n),
                 d = c + 1;
      indices.insert(indices.end(), {a, b, d, a, d, c});
    }
  }
  return indices;
}

WaveSurface::WaveSurface(std::vector<SurfaceWave> waves, double half_size, int cells)
    : waves_(std::move(waves)),
      half_size_(half_size),
      cells_(cells),
      vertices_(static_cast<std::size_t>(cells + 1) * static_cast<std::size_t>(cells + 1) * 6),
      triangles_(vertices_, {3, 3}, grid_cell_indices(static_cast<std::size_t>(cells) + 1), true) {}

void WaveSurface::draw(double centre_x, double centre_y, double t) {
  const std::vector<double> xs = wave_grid_axis(centre_x, half_size_, cells_);
  const std::vector<double> ys = wave_grid_axis(centre_y, half_size_, cells_);
  const WaveSample sea = sample_waves(waves_, xs, ys, t);
  const std::size_t n = xs.size();
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t p = j * n + i;
      // NED: the surface is at z = -zeta; the normal of z + zeta(x, y) = 0 pointing down (+z) is
      // (d zeta/dx, d zeta/dy, 1) normalised.
      const Eigen::Vector3d normal = Eigen::Vector3d(sea.slope_x[p], sea.slope_y[p], 1.0).normalized();
      float* v = &vertices_[p * 6];
      v[0] = static_cast<float>(xs[i]);
      v[1] = static_cast<float>(ys[j]);
      v[2] = static_cast<float>(-sea.elevation[p]);
      v[3] = static_cast<float>(normal.x());
      v[4] = static_cast<float>(normal.y());
      v[5] = static_cast<float>(normal.z());
    }
  }
  triangles_.update(vertices_);
  triangles_.draw();
}

}  // namespace divesim::render
