#include "render/indexed_triangles.hpp"

#include <utility>

#include "render/gl.hpp"

namespace divesim::render {

IndexedTriangles::IndexedTriangles(std::span<const float> vertices,
                                   std::initializer_list<int> attribute_sizes,
                                   std::span<const std::uint32_t> indices, bool streamed)
    : index_count_(indices.size()) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size_bytes()), vertices.data(),
               streamed ? GL_STREAM_DRAW : GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size_bytes()), indices.data(),
               GL_STATIC_DRAW);
  std::size_t stride = 0;  // [floats]
  for (const int size : attribute_sizes) stride += static_cast<std::size_t>(size);
  GLuint attribute = 0;
  std::size_t offset = 0;
  for (const int size : attribute_sizes) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute++, size, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride * sizeof(float)),
                          reinterpret_cast<const void*>(offset));  // NOLINT: GL's offset-as-pointer
    offset += static_cast<std::size_t>(size) * sizeof(float);
  }
  glBindVertexArray(0);
}

IndexedTriangles::IndexedTriangles(IndexedTriangles&& other) noexcept
    : vao_(std::exchange(other.vao_, 0U)),
      vbo_(std::exchange(other.vbo_, 0U)),
      ebo_(std::exchange(other.ebo_, 0U)),
      index_count_(std::exchange(other.index_count_, 0U)) {}

IndexedTriangles::~IndexedTriangles() {
  if (vao_ == 0) return;
  glDeleteBuffers(1, &ebo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void IndexedTriangles::update(std::span<const float> vertices) const {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertices.size_bytes()), vertices.data());
}

void IndexedTriangles::draw() const {
  draw_range(0, index_count_);
}

void IndexedTriangles::draw_range(std::size_t first_index, std::size_t count) const {
  glBindVertexArray(vao_);
  glDrawElements(
      GL_TRIANGLES, static_cast<GLsizei>(count), GL_UNSIGNED_INT,
      reinterpret_cast<const void*>(first_index * sizeof(std::uint32_t)));  // NOLINT: GL's offset-as-pointer
}

}  // namespace divesim::render
