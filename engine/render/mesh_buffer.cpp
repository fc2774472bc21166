#include "render/mesh_buffer.hpp"

#include <utility>

#include "render/gl.hpp"

namespace divesim::render {
namespace {

const void* byte_offset(std::size_t bytes) { return reinterpret_cast<const void*>(bytes); }

}  // namespace

MeshBuffer::MeshBuffer(const Mesh& mesh) : index_count_(mesh.indices.size()) {
  static_assert(sizeof(Vertex) == 9 * sizeof(float), "Vertex must be tightly packed for the VBO");
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex));
  for (GLuint attribute = 0; attribute < 3; ++attribute) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, stride, byte_offset(attribute * 3 * sizeof(float)));
  }
  glBindVertexArray(0);
}

MeshBuffer::MeshBuffer(MeshBuffer&& other) noexcept
    : vao_(std::exchange(other.vao_, 0U)),
      vbo_(std::exchange(other.vbo_, 0U)),
      ebo_(std::exchange(other.ebo_, 0U)),
      index_count_(std::exchange(other.index_count_, 0U)) {}

MeshBuffer::~MeshBuffer() {
  if (vao_ == 0) return;
  glDeleteBuffers(1, &ebo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void MeshBuffer::draw() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
}

}  // namespace divesim::render
