// A mesh uploaded to the GPU (render/indexed_triangles.hpp), drawn as triangles. Attribute locations:
// 0 position, 1 normal, 2 colour — the layout every lit shader under shaders/ declares.
#pragma once

#include <cstddef>

#include "render/indexed_triangles.hpp"
#include "render/mesh.hpp"

namespace divesim::render {

class MeshBuffer {
 public:
  explicit MeshBuffer(const Mesh& mesh);

  void draw() const { triangles_.draw(); }
  std::size_t triangle_count() const { return triangles_.index_count() / 3; }

 private:
  IndexedTriangles triangles_;
};

}  // namespace divesim::render
