// A mesh uploaded to the GPU (one VAO, interleaved VBO, index buffer), drawn as triangles. Attribute
// locations: 0 position, 1 normal, 2 colour — the layout every lit shader under shaders/ declares.
#pragma once

#include <cstddef>

#include "render/mesh.hpp"

namespace divesim::render {

class MeshBuffer {
 public:
  explicit MeshBuffer(const Mesh& mesh);
  ~MeshBuffer();
  MeshBuffer(MeshBuffer&& other) noexcept;
  MeshBuffer& operator=(MeshBuffer&&) = delete;
  MeshBuffer(const MeshBuffer&) = delete;
  MeshBuffer& operator=(const MeshBuffer&) = delete;

  void draw() const;
  std::size_t triangle_count() const { return index_count_ / 3; }

 private:
  unsigned vao_ = 0, vbo_ = 0, ebo_ = 0;
  std::size_t index_count_ = 0;
};

}  // namespace divesim::render
