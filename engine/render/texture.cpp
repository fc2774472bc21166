#include "render/texture.hpp"

#include <stb_image.h>  // implementation lives in Debian's libstb

#include <cstddef>
#include <memory>
#include <stdexcept>

#include "render/gl.hpp"

namespace divesim::render {

Texture::Texture(const std::filesystem::path& file) {
  int channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load(file.c_str(), &width_, &height_, &channels, 3),
                                                   &stbi_image_free);
  if (!pixels) {
    throw std::runtime_error("cannot load texture " + file.string() + ": " + stbi_failure_reason());
  }
  const std::size_t texels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  std::array<double, 3> sum{};
  for (std::size_t i = 0; i < texels; ++i) {
    for (std::size_t c = 0; c < 3; ++c) sum[c] += pixels.get()[i * 3 + c];
  }
  for (std::size_t c = 0; c < 3; ++c)
    mean_rgb_[c] = static_cast<float>(sum[c] / (255.0 * static_cast<double>(texels)));
  glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // RGBA8 storage: the rasterizer's native texel layout (RGB8 is padded on upload anyway).
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGB, GL_UNSIGNED_BYTE, pixels.get());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  // Bilinear within the nearest mip level: trilinear doubles the texture cost on a CPU rasterizer for a
  // difference nobody sees through the fog.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

Texture::~Texture() {
  if (id_ != 0) glDeleteTextures(1, &id_);
}

void Texture::bind(unsigned unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, id_);
}

}  // namespace divesim::render
