#include "render/line_batch.hpp"

#include <cstddef>

#include "render/gl.hpp"

namespace divesim::render {

LineBatch::LineBatch() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  constexpr auto stride = static_cast<GLsizei>(sizeof(LineVertex));
  auto attribute = [&](GLuint index, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(LineVertex, start));
  attribute(1, 3, offsetof(LineVertex, end));
  attribute(2, 2, offsetof(LineVertex, corner));
  attribute(3, 4, offsetof(LineVertex, colour));
  attribute(4, 1, offsetof(LineVertex, width));
  glBindVertexArray(0);
}

LineBatch::~LineBatch() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void LineBatch::add_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector4f& colour,
                            float width_px) {
  auto vertex = [&](float end, float side) {
    LineVertex v{};
    for (int k = 0; k < 3; ++k) {
      v.start[k] = static_cast<float>(a[k]);
      v.end[k] = static_cast<float>(b[k]);
    }
    v.corner[0] = end;
    v.corner[1] = side;
    for (int k = 0; k < 4; ++k) v.colour[k] = colour[k];
    v.width = width_px;
    vertices_.push_back(v);
  };
  vertex(0, -1);
  vertex(1, -1);
  vertex(1, 1);
  vertex(0, -1);
  vertex(1, 1);
  vertex(0, 1);
}

void LineBatch::add_polyline(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4f& colour,
                             float width_px) {
  for (std::size_t i = 1; i < points.size(); ++i) add_segment(points[i - 1], points[i], colour, width_px);
}

void LineBatch::draw() {
  if (vertices_.empty()) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(LineVertex)),
               vertices_.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
}

}  // namespace divesim::render
