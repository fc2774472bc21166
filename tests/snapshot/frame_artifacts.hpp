// What a failed frame comparison leaves in the build tree: <stem>.actual.png, .expected.png and .diff.png.
#pragma once

#include <string>

#include "image_diff.hpp"

namespace divesim::snapshot {

// Returns the lines naming the files written.
std::string keep_image_artifacts(const std::string& scenario, const std::string& stem, const RgbImage& actual,
                                 const RgbImage& expected, const ImageDiff& diff);

}  // namespace divesim::snapshot
