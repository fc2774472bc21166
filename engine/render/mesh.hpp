// A triangle mesh on the CPU: interleaved position, normal and colour per vertex (body axes for the
// vehicle: x forward, y starboard, z down, metres).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace divesim::render {

struct Vertex {
  Eigen::Vector3f position;
  Eigen::Vector3f normal;
  Eigen::Vector3f color;  // linear RGB albedo in [0, 1]
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles

  std::size_t triangle_count() const { return indices.size() / 3; }
  std::uint32_t next_index() const { return static_cast<std::uint32_t>(vertices.size()); }
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    indices.push_back(a);
    indices.push_back(b);
    indices.push_back(c);
  }
};

}  // namespace divesim::render
