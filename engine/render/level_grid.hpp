// A level grid in [-1, 1]^2, dense at the centre and coarse at the edges (the spacing of
// wave_grid_axis), drawn in place of a single quad where a shader needs per-vertex terms that a 400 m
// quad's four corners cannot carry: the seabed's fog and the reference sheet's fade with distance. A
// CPU rasterizer pays per fragment, not per vertex, so moving smooth terms to the vertices is the cheap
// way to shade a floor that covers most of the screen. Attribute 0: vec2 corner, as the quad shaders read.
#pragma once

#include "render/indexed_triangles.hpp"

namespace divesim::render {

class LevelGrid {
 public:
  explicit LevelGrid(int cells);  // needs a current GL context

  void draw() const { triangles_.draw(); }

 private:
  IndexedTriangles triangles_;
};

}  // namespace divesim::render
