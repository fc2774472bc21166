// An RGB(A) image file (PNG, via stb_image) uploaded as a mip-mapped, repeating GL texture.
#pragma once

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

 private:
  unsigned id_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace divesim::render
