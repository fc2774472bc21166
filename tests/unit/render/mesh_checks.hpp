// What culling back faces relies on, for any generated vehicle part: the mesh is closed (every edge, by
// position, is walked as often one way as the other) and each triangle's winding gives the outward side
// its vertex normals point to.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <map>
#include <utility>

#include "render/mesh.hpp"

namespace divesim::render::testing {

struct MeshCheck {
  std::size_t proper_triangles = 0;  // not collapsed (a nose tip's ring is)
  std::size_t wound_outward = 0;     // of those, wound toward their vertex normals
  std::size_t open_edges = 0;        // directed edges without their reverse as often
  double volume = 0.0;               // signed, by the divergence theorem [m^3]: > 0 when wound outward
};

inline MeshCheck check_mesh(const Mesh& mesh) {
  MeshCheck out;
  const auto& v = mesh.vertices;
  const auto& idx = mesh.indices;
  std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, int> walked;  // directed edge -> count
  auto key = [&](std::uint32_t i) {
    return std::array<float, 3>{v[i].position.x(), v[i].position.y(), v[i].position.z()};
  };
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    const std::uint32_t a = idx[t], b = idx[t + 1], c = idx[t + 2];
    ++walked[{key(a), key(b)}];
    ++walked[{key(b), key(c)}];
    ++walked[{key(c), key(a)}];
    out.volume +=
        v[a].position.cast<double>().dot(v[b].position.cast<double>().cross(v[c].position.cast<double>())) /
        6.0;
    const Eigen::Vector3f face = (v[b].position - v[a].position).cross(v[c].position - v[a].position);
    if (face.norm() < 1e-9F) continue;
    ++out.proper_triangles;
    out.wound_outward += face.dot(v[a].normal + v[b].normal + v[c].normal) > 0.0F;
  }
  for (const auto& [edge, count] : walked) {
    const auto back = walked.find({edge.second, edge.first});
    out.open_edges += back == walked.end() || back->second != count;
  }
  return out;
}

}  // namespace divesim::render::testing
