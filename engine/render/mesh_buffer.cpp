#include "render/mesh_buffer.hpp"

namespace divesim::render {
namespace {

std::span<const float> floats_of(const std::vector<Vertex>& vertices) {
  static_assert(sizeof(Vertex) == 9 * sizeof(float), "Vertex must be tightly packed for the VBO");
  return {reinterpret_cast<const float*>(vertices.data()), vertices.size() * 9};
}

}  // namespace

MeshBuffer::MeshBuffer(const Mesh& mesh) : triangles_(floats_of(mesh.vertices), {3, 3, 3}, mesh.indices) {}

}  // namespace divesim::render
