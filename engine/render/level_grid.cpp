#include "render/level_grid.hpp"

#include <cstdint>
#include <vector>

#include "render/gl.hpp"
#include "render/wave_surface.hpp"

namespace divesim::render {

LevelGrid::LevelGrid(int cells) {
  const std::vector<double> axis = wave_grid_axis(0.0, 1.0, cells);
  const auto n = axis.size();
  std::vector<float> corners;
  corners.reserve(n * n * 2);
  for (double y : axis) {
    for (double x : axis) corners.insert(corners.end(), {static_cast<float>(x), static_cast<float>(y)});
  }
  const std::vector<std::uint32_t> indices = grid_cell_indices(n);
  index_count_ = static_cast<int>(indices.size());
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corners.size() * sizeof(float)), corners.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
}

LevelGrid::~LevelGrid() {
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &ebo_);
  glDeleteVertexArrays(1, &vao_);
}

void LevelGrid::draw() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace divesim::render
