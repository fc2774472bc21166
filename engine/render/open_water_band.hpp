// Where open water can show: the view directions that meet neither the seabed nor the sea surface. Below
// the camera every direction steeper than the seabed's edge meets the seabed (a disc around the camera);
// above it every direction steeper than the surface's reach meets the surface. Between the two lies a
// band around the horizon, and the open water (background.frag) is drawn on a cylinder spanning just
// that band instead of a triangle over the whole screen: llvmpipe pays for every block a triangle covers
// (rasterising, interpolating, testing depth) even where the depth test then rejects every pixel
// (engine/render/README.md "Choices"; how to measure it: "Speed").
#pragma once

#include <Eigen/Core>
#include <optional>

namespace divesim::render {

// The cylinder the band is drawn on: centred on the camera, radius [m], its top and bottom edges [m, NED z].
struct OpenWaterBand {
  double radius = 0.0;
  double top_z = 0.0;
  double bottom_z = 0.0;
};

struct OpenWaterBounds {
  double seabed_z = 0.0;       // depth of the level seabed [m]
  double seabed_reach = 0.0;   // [m]: the seabed covers at least the disc of this radius around the camera
  double surface_reach = 0.0;  // [m]: the surface covers at least the disc of this radius around the camera
  double surface_lift = 0.0;   // [m]: how far from z = 0 the surface may rise or fall (the waves' amplitudes)
  double band_radius = 0.0;    // [m]: beyond both reaches, inside the far clip plane
};

// The band for a camera at `eye`, with a margin; nullopt when the camera is not below the surface's deepest
// trough and above the seabed with both in reach, and open water may show anywhere (then the whole screen).
std::optional<OpenWaterBand> open_water_band(const Eigen::Vector3d& eye, const OpenWaterBounds& bounds);

}  // namespace divesim::render
