// An RGB(A) image file (PNG, via stb_image) uploaded as a mip-mapped, repeating GL texture.
#pragma once

#include <array>
#include <filesystem>

namespace divesim::render {

class Texture {
 public:
  // Throws std::runtime_error naming the file when it cannot be read or decoded.
  explicit Texture(const std::filesystem::path& file);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  void bind(unsigned unit) const;
  int width() const { return width_; }
  int height() const { return height_; }
  // The image's mean colour (0-1 per channel): what its smallest mip level shows, and what a surface
  // too far to show its detail is given instead (seabed_rings.hpp).
  const std::array<float, 3>& mean_rgb() const { return mean_rgb_; }

 private:
  unsigned id_ = 0;
  int width_ = 0, height_ = 0;
  std::array<float, 3> mean_rgb_{};
};

}  // namespace divesim::render
