// Triangles on the GPU: one VAO, an interleaved float vertex buffer and a 32-bit index buffer. The one
// place the renderer's meshes (hull parts, level grids, the wave surface) create, fill and free them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>

namespace divesim::render {

class IndexedTriangles {
 public:
  // attribute_sizes: float components of attributes 0, 1, ... in each interleaved vertex. streamed:
  // the vertices are replaced every frame (update); otherwise uploaded once. Needs a current GL context.
  IndexedTriangles(std::span<const float> vertices, std::initializer_list<int> attribute_sizes,
                   std::span<const std::uint32_t> indices, bool streamed = false);
  ~IndexedTriangles();
  IndexedTriangles(IndexedTriangles&& other) noexcept;
  IndexedTriangles& operator=(IndexedTriangles&&) = delete;
  IndexedTriangles(const IndexedTriangles&) = delete;
  IndexedTriangles& operator=(const IndexedTriangles&) = delete;

  // New vertex data of the size given at construction.
  void update(std::span<const float> vertices) const;
  void draw() const;
  void draw_range(std::size_t first_index, std::size_t count) const;  // count indices from first_index
  std::size_t index_count() const { return index_count_; }

 private:
  unsigned vao_ = 0, vbo_ = 0, ebo_ = 0;
  std::size_t index_count_ = 0;
};

}  // namespace divesim::render
