// PNG output through Debian's libstb (stb_image_write; its implementation is in libstb, so this project
// never defines STB_IMAGE_WRITE_IMPLEMENTATION). Written under a temporary name and renamed when complete.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace divesim::render {

// rgb: width*height*3 bytes, top row first. Throws sim::OutputError when the file cannot be written.
void write_png(const std::filesystem::path& file, int width, int height,
               const std::vector<std::uint8_t>& rgb);

}  // namespace divesim::render
