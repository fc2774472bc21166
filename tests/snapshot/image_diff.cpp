#include "image_diff.hpp"

#include <stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace divesim::snapshot {

ImageDiff compare_images(const RgbImage& expected, const RgbImage& actual, const ImageTolerance& tolerance) {
  ImageDiff d;
  if (expected.width != actual.width || expected.height != actual.height) {
    d.same_size = false;
    return d;
  }
  d.diff = expected;
  const std::size_t pixels =
      static_cast<std::size_t>(expected.width) * static_cast<std::size_t>(expected.height);
  for (std::size_t i = 0; i < pixels; ++i) {
    int largest = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      largest = std::max(largest, std::abs(int{expected.rgb[3 * i + c]} - int{actual.rgb[3 * i + c]}));
    }
    d.max_channel_difference = std::max(d.max_channel_difference, largest);
    std::uint8_t* out = &d.diff.rgb[3 * i];
    if (largest > tolerance.channel_bound) {
      ++d.differing;
      out[0] = static_cast<std::uint8_t>(std::min(255, 128 + largest));
      out[1] = 0;
      out[2] = 0;
    } else {
      // Dimmed grey of the golden, so the red stands out and the scene is still recognisable.
      const int grey = (int{out[0]} + int{out[1]} + int{out[2]}) / 9;
      out[0] = out[1] = out[2] = static_cast<std::uint8_t>(grey);
    }
  }
  return d;
}

std::string ImageDiff::summary(const ImageTolerance& t) const {
  if (!same_size) return "the frame and its golden differ in size";
  return std::to_string(differing) + " pixels differ by more than " + std::to_string(t.channel_bound) +
         " levels (allowed " + std::to_string(t.max_differing) + "); largest channel difference " +
         std::to_string(max_channel_difference);
}

RgbImage read_png(const std::filesystem::path& file) {
  int width = 0, height = 0, channels = 0;
  const std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(file.c_str(), &width, &height, &channels, 3),
                                                       stbi_image_free);
  if (!data)
    throw std::runtime_error(file.string() + ": cannot be read as PNG (" + stbi_failure_reason() + ")");
  RgbImage image{width, height, {}};
  image.rgb.assign(data.get(),
                   data.get() + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3U);
  return image;
}

}  // namespace divesim::snapshot
