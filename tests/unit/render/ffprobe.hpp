// Reads a video's stream facts with Debian's ffprobe (what a player would see).
#pragma once

#include <filesystem>
#include <string>

namespace divesim::render::testing {

struct VideoFacts {
  std::string codec, pix_fmt;
  int width = 0, height = 0;
  long frames = 0;        // counted by decoding
  double duration_s = 0;  // container duration
};

VideoFacts probe(const std::filesystem::path& video);

}  // namespace divesim::render::testing
