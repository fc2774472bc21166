// The seabed as rings around the camera, in two parts: out to the slant distance where the fog has hidden
// the sand's texture (SeabedDetail), drawn with the texture and the caustics; beyond it, flat-shaded with
// their means. On a CPU rasterizer a pixel costs its shader: the textured shader is the frame's most
// expensive, and past 140 m the water hides 89 % of what it would show (water.glsl's fog), so the far
// part, about half of the seabed's pixels in the chase view, is drawn without it (engine/render/README.md
// "Choices" and "Speed"). The two parts share the ring at the split radius, and the textured
// shader fades to the same means before it, so no seam shows.
//
// Rings, not a square grid: the fog and the texture's level of detail depend on the distance from the
// camera, so rings centred on it carry them per vertex with the fewest vertices, and put the split on
// a ring, exactly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/indexed_triangles.hpp"

namespace divesim::render {

// Where the seabed's detail ends: slant distances from the camera [m]. Detail (the texture's deviation
// from its mean colour, the caustics' from theirs) fades over [fade_start, fade_end]; nothing is textured
// beyond fade_end. Fog at 100 m: 0.80, at 140 m: 0.89 (water.glsl's kFogDensity, 0.016 / m).
struct SeabedDetail {
  double fade_start_m = 100.0;
  double fade_end_m = 140.0;
};

// The rings' layout (no GL): ring 0 is the centre, ring k has `sectors` vertices at radius radii[k - 1];
// the near part's triangles come first in `indices`, then the far part's.
struct SeabedRingLayout {
  std::vector<double> radii;           // [m], increasing; radii[near_rings - 1] is the split radius
  std::vector<float> corners;          // x, y offsets from the centre [m], vertex 0 the centre
  std::vector<std::uint32_t> indices;  // triangles
  std::size_t near_index_count = 0;    // the first near_index_count indices are the near part
};

inline constexpr int kSeabedSectors = 32;
inline constexpr int kSeabedNearRings = 8;
inline constexpr int kSeabedFarRings = 3;

// Near rings at split_radius * (k / near_rings)^2 (dense where the level of detail changes fastest, under
// the camera), far rings from the split radius to outer_radius at the same kind of spacing. split_radius is
// clamped to [1 m, outer_radius / 2].
SeabedRingLayout seabed_ring_layout(double split_radius, double outer_radius);

// The radius of the disc around the camera the rings cover whole: the outer ring's polygon's inner edge.
double seabed_reach(double outer_radius);

// The horizontal radius at which a floor `height` below the camera is `slant_distance` away (0 when the
// floor itself is further).
double ring_radius_at_distance(double slant_distance, double height);

class SeabedRings {
 public:
  SeabedRings();  // needs a current GL context

  // Lays the rings out for a floor `height` [m] below the camera, out to `outer_radius` [m].
  void update(double height, double outer_radius, const SeabedDetail& detail);
  void draw_near() const;
  void draw_far() const;

 private:
  explicit SeabedRings(const SeabedRingLayout& layout);

  IndexedTriangles triangles_;
  std::size_t near_index_count_ = 0;
};

}  // namespace divesim::render
