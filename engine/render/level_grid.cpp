#include "render/level_grid.hpp"

#include <cstdint>
#include <vector>

#include "render/wave_surface.hpp"

namespace divesim::render {

namespace {

std::vector<float> level_corners(int cells) {
  const std::vector<double> axis = wave_grid_axis(0.0, 1.0, cells);
  std::vector<float> corners;
  corners.reserve(axis.size() * axis.size() * 2);
  for (double y : axis) {
    for (double x : axis) corners.insert(corners.end(), {static_cast<float>(x), static_cast<float>(y)});
  }
  return corners;
}

}  // namespace

LevelGrid::LevelGrid(int cells)
    : triangles_(level_corners(cells), {2}, grid_cell_indices(static_cast<std::size_t>(cells) + 1)) {}

}  // namespace divesim::render
