#include "render/seabed_rings.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace divesim::render {

namespace {

std::uint32_t ring_vertex(int ring, int sector) {  // ring >= 1
  return static_cast<std::uint32_t>(1 + (ring - 1) * kSeabedSectors + sector % kSeabedSectors);
}

}  // namespace

double ring_radius_at_distance(double slant_distance, double height) {
  const double squared = slant_distance * slant_distance - height * height;
  return squared > 0.0 ? std::sqrt(squared) : 0.0;
}

SeabedRingLayout seabed_ring_layout(double split_radius, double outer_radius) {
  SeabedRingLayout layout;
  const double split = std::clamp(split_radius, 1.0, 0.5 * outer_radius);
  for (int k = 1; k <= kSeabedNearRings; ++k) {
    const double f = static_cast<double>(k) / kSeabedNearRings;
    layout.radii.push_back(split * f * f);
  }
  for (int k = 1; k <= kSeabedFarRings; ++k) {
    const double f = static_cast<double>(k) / kSeabedFarRings;
    layout.radii.push_back(split + (outer_radius - split) * f * f);
  }
  layout.corners = {0.0F, 0.0F};
  for (const double r : layout.radii) {
    for (int s = 0; s < kSeabedSectors; ++s) {
      const double a = 2.0 * std::numbers::pi * s / kSeabedSectors;
      layout.corners.insert(layout.corners.end(),
                            {static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
    }
  }
  auto& ix = layout.indices;
  for (int s = 0; s < kSeabedSectors; ++s)
    ix.insert(ix.end(), {0U, ring_vertex(1, s), ring_vertex(1, s + 1)});
  const int rings = kSeabedNearRings + kSeabedFarRings;
  for (int k = 1; k < rings; ++k) {
    if (k == kSeabedNearRings) layout.near_index_count = ix.size();
    for (int s = 0; s < kSeabedSectors; ++s) {
      const std::uint32_t a = ring_vertex(k, s), b = ring_vertex(k, s + 1), c = ring_vertex(k + 1, s),
                          d = ring_vertex(k + 1, s + 1);
      ix.insert(ix.end(), {a, c, d, a, d, b});
    }
  }
  return layout;
}

SeabedRings::SeabedRings() : SeabedRings(seabed_ring_layout(1.0, 2.0)) {}  // radii come with update()

SeabedRings::SeabedRings(const SeabedRingLayout& layout)
    : triangles_(layout.corners, {2}, layout.indices, true), near_index_count_(layout.near_index_count) {}

void SeabedRings::update(double height, double outer_radius, const SeabedDetail& detail) {
  triangles_.update(
      seabed_ring_layout(ring_radius_at_distance(detail.fade_end_m, height), outer_radius).corners);
}

void SeabedRings::draw_near() const {
  triangles_.draw_range(0, near_index_count_);
}

void SeabedRings::draw_far() const {
  triangles_.draw_range(near_index_count_, triangles_.index_count() - near_index_count_);
}

}  // namespace divesim::render
