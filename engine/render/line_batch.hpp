// Collects world-space line segments of constant pixel width for one frame and draws them in one call
// (shaders/line.vert). Used for the trail, the reference line and the depth ruler.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace divesim::render {

class ShaderProgram;

class LineBatch {
 public:
  LineBatch();
  ~LineBatch();
  LineBatch(const LineBatch&) = delete;
  LineBatch& operator=(const LineBatch&) = delete;

  void clear() { vertices_.clear(); }
  void add_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector4f& colour,
                   float width_px);
  // Joins consecutive points.
  void add_polyline(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4f& colour,
                    float width_px);
  // Uploads and draws with the bound line program (its u_view_projection and u_viewport already set).
  void draw();
  std::size_t segment_count() const { return vertices_.size() / 6; }

 private:
  struct LineVertex {
    float start[3];
    float end[3];
    float corner[2];
    float colour[4];
    float width;
  };
  std::vector<LineVertex> vertices_;
  unsigned vao_ = 0, vbo_ = 0;
};

}  // namespace divesim::render
