#include "render/image_file.hpp"

#include <stb_image_write.h>

#include <stdexcept>

#include "common/atomic_file.hpp"

namespace divesim::render {

void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3U) {
    throw std::invalid_argument("write_png: pixel buffer does not match " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  common::AtomicFile out(file);
  if (stbi_write_png(out.temp_path().c_str(), width, height, 3, rgb.data(), width * 3) == 0) {
    throw common::OutputError("cannot write " + file.string());
  }
  out.commit();
}

}  // namespace divesim::render
