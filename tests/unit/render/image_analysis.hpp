// Pixel measurements the frame tests assert on.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace divesim::render::testing {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // top row first
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() +
           (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3U;
  }
};

// A PNG file as RGB (empty when it cannot be read).
Image read_png(const std::filesystem::path& file);

// The hull's saturated yellow (hull_albedo under any underwater lighting): red and green well above blue,
// green close to red.
bool is_hull_colour(const std::uint8_t* p);

struct MaskShape {
  std::size_t pixels = 0;
  double centroid_x = 0, centroid_y = 0;  // [px], y up
  double axis_angle_deg = 0;              // principal axis, counter-clockwise from +x (screen right)
};
MaskShape hull_shape(const Image& image);

// The pixels of a paint (render/fleet.hpp) under the scene's lighting and fog, inside [x0, x1) x [y0, y1):
// saturated and bright enough, with a hue within 28 degrees of the paint's (the water's saturated
// blue-green lies 45 degrees or more from the first four paints' hues).
struct PaintPixels {
  std::size_t pixels = 0;
  double centroid_x = 0, centroid_y = 0;  // [px], top-left origin
};
PaintPixels paint_pixels(const Image& image, const float paint[3], int x0, int y0, int x1, int y1);
// The hue of an RGB colour in degrees [0, 360), its saturation and value in [0, 1] (HSV).
void hsv(double r, double g, double b, double& hue, double& saturation, double& value);

// Pixels whose RGB differs by more than `tolerance` in any channel, inside [x0, x1) x [y0, y1).
std::size_t differing_pixels(const Image& a, const Image& b, int x0, int y0, int x1, int y1,
                             int tolerance = 8);

}  // namespace divesim::render::testing
