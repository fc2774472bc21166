// Pixel comparison of a rendered frame with its golden: a pixel differs when any channel is off by more
// than the per-pixel bound; the frame passes when no more than the allowed number of pixels differ. The
// diff image shows the golden dimmed to grey with the differing pixels in red (brighter = larger).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace divesim::snapshot {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, top row first
};

struct ImageTolerance {
  int channel_bound = 0;          // largest accepted |difference| of one channel [0, 255]
  std::size_t max_differing = 0;  // pixels allowed beyond channel_bound
};

// 320x180 golden frames: llvmpipe is deterministic on one machine; the bounds leave room for a different
// CPU's SIMD path (1-2 levels of rounding in shading, a few edge pixels of rasterisation).
inline constexpr ImageTolerance kFrameTolerance{4, 60};  // 60 px = 0.1 % of 320x180

struct ImageDiff {
  bool same_size = true;
  std::size_t differing = 0;  // pixels beyond the channel bound
  int max_channel_difference = 0;
  RgbImage diff;  // the visual diff (golden size), empty when the sizes differ
  bool passes(const ImageTolerance& t) const { return same_size && differing <= t.max_differing; }
  std::string summary(const ImageTolerance& t) const;
};

ImageDiff compare_images(const RgbImage& expected, const RgbImage& actual, const ImageTolerance& tolerance);

// PNG through Debian's libstb (stb_image). Throws std::runtime_error when the file cannot be read.
RgbImage read_png(const std::filesystem::path& file);

}  // namespace divesim::snapshot
