#include "render/seabed_rings.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace divesim::render {

double ring_radius_at_distance(double slant_distance, double height) {
  const double squared = slant_distance * slant_distance - height * height;
  return squared > 0.0 ? std::sqrt(squared) : 0.0;
}

double seabed_reach(double outer_radius) {
  return outer_radius * std::cos(std::numbers::pi / kSeabedSectors);
}

namespace {

std::uint32_t ring_vertex(int ring, int sector) {  // ring >= 1
  return static_cast<std::uint32_t>(1 + (ring - 1) * kSeabedSectors + sector % kSeabedSectors);
}

std::vector<double> ring_radii(double split_radius, double outer_radius) {
  const double split = std::clamp(split_radius, 1.0, 0.5 * outer_radius);
  std::vector<double> radii;
  for (int k = 1; k <= kSeabedNearRings; ++k) {
    const double f = static_cast<double>(k) / kSeabedNearRings;
    radii.push_back(split * f * f);
  }
  for (int k = 1; k <= kSeabedFarRings; ++k) {
    const double f = static_cast<double>(k) / kSeabedFarRings;
    radii.push_back(split + (outer_radius - split) * f * f);
  }
  return radii;
}

std::vector<float> ring_corners(const std::vector<double>& radii) {
  std::vector<float> corners{0.0F, 0.0F};
  for (const double r : radii) {
    for (int s = 0; s < kSeabedSectors; ++s) {
      const double a = 2.0 * std::numbers::pi * s / kSeabedSectors;
      corners.insert(corners.end(),
                     {static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
    }
  }
  return corners;
}

// The triangles, the same for any radii: the centre's fan and the near rings, then the far rings.
std::vector<std::uint32_t> ring_indices(std::size_t& near_index_count) {
  std::vector<std::uint32_t> ix;
  for (int s = 0; s < kSeabedSectors; ++s)
    ix.insert(ix.end(), {0U, ring_vertex(1, s), ring_vertex(1, s + 1)});
  const int rings = kSeabedNearRings + kSeabedFarRings;
  for (int k = 1; k < rings; ++k) {
    if (k == kSeabedNearRings) near_index_count = ix.size();
    for (int s = 0; s < kSeabedSectors; ++s) {
      const std::uint32_t a = ring_vertex(k, s), b = ring_vertex(k, s + 1), c = ring_vertex(k + 1, s),
                          d = ring_vertex(k + 1, s + 1);
      ix.insert(ix.end(), {a, c, d, a, d, b});
    }
  }
  return ix;
}

}  // namespace

SeabedRingLayout seabed_ring_layout(double split_radius, double outer_radius) {
  SeabedRingLayout layout;
  layout.radii = ring_radii(split_radius, outer_radius);
  layout.corners = ring_corners(layout.radii);
  layout.indices = ring_indices(layout.near_index_count);
  return layout;
}

SeabedRings::SeabedRings() : SeabedRings(seabed_ring_layout(1.0, 2.0)) {}  // radii come with update()

SeabedRings::SeabedRings(const SeabedRingLayout& layout)
    : triangles_(layout.corners, {2}, layout.indices, true), near_index_count_(layout.near_index_count) {}

void SeabedRings::update(double height, double outer_radius, const SeabedDetail& detail) {
  // Only the radii change from frame to frame; the triangles stay.
  triangles_.update(
      ring_corners(ring_radii(ring_radius_at_distance(detail.fade_end_m, height), outer_radius)));
}

void SeabedRings::draw_near() const {
  triangles_.draw_range(0, near_index_count_);
}

void SeabedRings::draw_far() const {
  triangles_.draw_range(near_index_count_, triangles_.index_count() - near_index_count_);
}

}  // namespace divesim::render
