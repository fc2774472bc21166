#include "ffprobe.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace divesim::render::testing {

VideoFacts probe(const std::filesystem::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames:format=duration -of default=noprint_wrappers=1 "
      "'" +
      video.string() + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), &pclose);
  if (!pipe) throw std::runtime_error("cannot run ffprobe");
  std::map<std::string, std::string> fields;
  char line[256];
  while (std::fgets(line, sizeof(line), pipe.get()) != nullptr) {
    std::string text(line);
    const auto eq = text.find('=');
    if (eq == std::string::npos) continue;
    std::string value = text.substr(eq + 1);
    while (!value.empty() && (value.back() == '\n' || value.back() == '\r')) value.pop_back();
    fields[text.substr(0, eq)] = value;
  }
  VideoFacts facts;
  facts.codec = fields["codec_name"];
  facts.pix_fmt = fields["pix_fmt"];
  facts.width = fields.count("width") ? std::stoi(fields["width"]) : 0;
  facts.height = fields.count("height") ? std::stoi(fields["height"]) : 0;
  facts.frames = fields.count("nb_read_frames") ? std::stol(fields["nb_read_frames"]) : 0;
  facts.duration_s = fields.count("duration") ? std::stod(fields["duration"]) : 0.0;
  return facts;
}

}  // namespace divesim::render::testing
