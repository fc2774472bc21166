// A level grid in [-1, 1]^2, dense at the centre and coarse at the edges (the spacing of
// wave_grid_axis), drawn in place of a single quad where a shader needs per-vertex terms that a 400 m
// quad's four corners cannot carry: the seabed's fog and the reference sheet's fade with distance. A
// CPU rasterizer pays per fragment, not per vertex, so moving smooth terms to the vertices is the cheap
// way to shade a floor that covers most of the screen. Attribute 0: vec2 corner, as the quad shaders read.
#pragma once

namespace divesim::render {

class LevelGrid {
 public:
  explicit LevelGrid(int cells);  // needs a current GL context
  ~LevelGrid();
  LevelGrid(const LevelGrid&) = delete;
  LevelGrid& operator=(const LevelGrid&) = delete;

  void draw() const;

 private:
  unsigned vao_ = 0, vbo_ = 0, ebo_ = 0;
  int index_count_ = 0;
};

}  // namespace divesim::render
