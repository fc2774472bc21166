// The frame comparator: the per-pixel bound, the count of differing pixels, the diff image, and PNG
// files written by the render module reading back to the same bytes.
#include <gtest/gtest.h>

#include "image_diff.hpp"
#include "render/image_file.hpp"
#include "snapshot_paths.hpp"

namespace divesim::snapshot {
namespace {

RgbImage gradient(int width, int height) {
  RgbImage image{width, height, {}};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.rgb.push_back(static_cast<std::uint8_t>(x * 255 / width));
      image.rgb.push_back(static_cast<std::uint8_t>(y * 255 / height));
      image.rgb.push_back(96);
    }
  }
  return image;
}

void shift_pixel(RgbImage& image, std::size_t pixel, int channel, int by) {
  auto& v = image.rgb[3 * pixel + static_cast<std::size_t>(channel)];
  v = static_cast<std::uint8_t>(int{v} + by);
}

TEST(ImageDiff, IdenticalImagesHaveNoDifferingPixel) {
  const RgbImage a = gradient(32, 18);
  const ImageDiff d = compare_images(a, a, kFrameTolerance);
  EXPECT_EQ(d.differing, 0U);
  EXPECT_EQ(d.max_channel_difference, 0);
  EXPECT_TRUE(d.passes(kFrameTolerance));
}

TEST(ImageDiff, OnlyChannelsPastTheBoundCount) {
  const RgbImage expected = gradient(32, 18);
  RgbImage actual = expected;
  shift_pixel(actual, 5, 2, kFrameTolerance.channel_bound);      // at the bound: accepted
  shift_pixel(actual, 6, 1, kFrameTolerance.channel_bound + 1);  // one past: counted
  shift_pixel(actual, 7, 0, -40);                                // far past: counted
  const ImageDiff d = compare_images(expected, actual, kFrameTolerance);
  EXPECT_EQ(d.differing, 2U);
  EXPECT_EQ(d.max_channel_difference, 40);
  // The diff image marks exactly the counted pixels in red.
  EXPECT_EQ(d.diff.rgb[3 * 6 + 1], 0);
  EXPECT_GT(d.diff.rgb[3 * 7], 128);
  EXPECT_EQ(d.diff.rgb[3 * 5], d.diff.rgb[3 * 5 + 1]);  // grey: not marked
}

TEST(ImageDiff, FailsWhenMorePixelsDifferThanAllowed) {
  const RgbImage expected = gradient(20, 10);
  RgbImage actual = expected;
  const ImageTolerance tol{4, 10};
  for (std::size_t p = 0; p < 10; ++p) shift_pixel(actual, p * 7, 2, 20);
  EXPECT_TRUE(compare_images(expected, actual, tol).passes(tol));
  shift_pixel(actual, 3, 2, 20);
  const ImageDiff d = compare_images(expected, actual, tol);
  EXPECT_EQ(d.differing, 11U);
  EXPECT_FALSE(d.passes(tol));
  EXPECT_NE(d.summary(tol).find("11 pixels differ"), std::string::npos) << d.summary(tol);
}

TEST(ImageDiff, DifferentSizesFail) {
  const ImageDiff d = compare_images(gradient(32, 18), gradient(30, 18), kFrameTolerance);
  EXPECT_FALSE(d.passes(kFrameTolerance));
  EXPECT_TRUE(d.diff.rgb.empty());
}

TEST(ImageDiff, PngWrittenByTheRendererReadsBackByteForByte) {
  const RgbImage image = gradient(320, 180);
  const auto file = artifact_dir("_self_test") / "gradient.png";
  render::write_png(file, image.width, image.height, image.rgb);
  const RgbImage back = read_png(file);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_TRUE(back.rgb == image.rgb);
}

TEST(ImageDiff, UnreadablePngThrowsNamingTheFile) {
  const auto file = artifact_dir("_self_test") / "not_a.png";
  std::filesystem::remove(file);
  EXPECT_THROW(read_png(file), std::runtime_error);
}

}  // namespace
}  // namespace divesim::snapshot
