#include "frame_artifacts.hpp"

#include "render/image_file.hpp"
#include "snapshot_paths.hpp"

namespace divesim::snapshot {

std::string keep_image_artifacts(const std::string& scenario, const std::string& stem, const RgbImage& actual,
                                 const RgbImage& expected, const ImageDiff& diff) {
  const auto dir = artifact_dir(scenario);
  const auto actual_file = dir / (stem + ".actual.png");
  const auto expected_file = dir / (stem + ".expected.png");
  render::write_png(actual_file, actual.width, actual.height, actual.rgb);
  render::write_png(expected_file, expected.width, expected.height, expected.rgb);
  std::string lines = "  actual   " + actual_file.string() + "\n  expected " + expected_file.string() + "\n";
  if (!diff.diff.rgb.empty()) {
    const auto diff_file = dir / (stem + ".diff.png");
    render::write_png(diff_file, diff.diff.width, diff.diff.height, diff.diff.rgb);
    lines += "  diff     " + diff_file.string() + " (differing pixels in red)\n";
  }
  return lines;
}

}  // namespace divesim::snapshot
