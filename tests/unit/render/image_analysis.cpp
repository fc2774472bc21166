#include "image_analysis.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace divesim::render::testing {

Image read_png(const std::filesystem::path& file) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(file.c_str(), &image.width, &image.height, &channels, 3);
  if (data == nullptr) return image;
  image.rgb.assign(
      data, data + static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3U);
  stbi_image_free(data);
  return image;
}

bool is_hull_colour(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  // Yellow, not orange: green close to red (the reference markers are orange, g ~ 0.5 r).
  return r > 70 && g > 0.62 * r && r - b > 0.45 * r && g - b > 0.30 * g;
}

void hsv(double r, double g, double b, double& hue, double& saturation, double& value) {
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  value = hi;
  saturation = hi > 0.0 ? (hi - lo) / hi : 0.0;
  hue = 0.0;
  if (hi - lo <= 0.0) return;
  if (hi == r) {
    hue = 60.0 * std::fmod((g - b) / (hi - lo) + 6.0, 6.0);
  } else if (hi == g) {
    hue = 60.0 * ((b - r) / (hi - lo) + 2.0);
  } else {
    hue = 60.0 * ((r - g) / (hi - lo) + 4.0);
  }
}

PaintPixels paint_pixels(const Image& image, const float paint[3], int x0, int y0, int x1, int y1) {
  double paint_hue = 0, paint_s = 0, paint_v = 0;
  hsv(static_cast<double>(paint[0]), static_cast<double>(paint[1]), static_cast<double>(paint[2]), paint_hue,
      paint_s, paint_v);
  PaintPixels found;
  for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y) {
    for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x) {
      const std::uint8_t* p = image.at(x, y);
      double h = 0, s = 0, v = 0;
      hsv(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0, h, s, v);
      const double apart = std::abs(std::remainder(h - paint_hue, 360.0));
      if (s < 0.45 || v < 0.25 || apart > 28.0) continue;
      ++found.pixels;
      found.centroid_x += x;
      found.centroid_y += y;
    }
  }
  if (found.pixels > 0) {
    found.centroid_x /= static_cast<double>(found.pixels);
    found.centroid_y /= static_cast<double>(found.pixels);
  }
  return found;
}

MaskShape hull_shape(const Image& image) {
  MaskShape m;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!is_hull_colour(image.at(x, y))) continue;
      const double px = x, py = image.height - 1 - y;  // y up
      ++m.pixels;
      sx += px;
      sy += py;
      sxx += px * px;
      syy += py * py;
      sxy += px * py;
    }
  }
  if (m.pixels == 0) return m;
  const auto n = static_cast<double>(m.pixels);
  m.centroid_x = sx / n;
  m.centroid_y = sy / n;
  const double cxx = sxx / n - m.centroid_x * m.centroid_x;
  const double cyy = syy / n - m.centroid_y * m.centroid_y;
  const double cxy = sxy / n - m.centroid_x * m.centroid_y;
  m.axis_angle_deg = 0.5 * std::atan2(2.0 * cxy, cxx - cyy) * 180.0 / std::numbers::pi;
  return m;
}

std::size_t differing_pixels(const Image& a, const Image& b, int x0, int y0, int x1, int y1, int tolerance) {
  std::size_t count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const auto* p = a.at(x, y);
      const auto* q = b.at(x, y);
      for (int c = 0; c < 3; ++c) {
        if (std::abs(p[c] - q[c]) > tolerance) {
          ++count;
          break;
        }
      }
    }
  }
  return count;
}

}  // namespace divesim::render::testing
