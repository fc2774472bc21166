// Where rendered frames go: an MP4 through ffmpeg, or a numbered PNG sequence. Each sink writes on its own
// thread so rendering (GL) and output (encode, compress, disk) overlap.
#pragma once

#include <cstdint>
#include <vector>

namespace divesim::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  FrameSink() = default;
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Queues one frame (width*height*4 bytes, top row first: RGBX, red, green, blue and a byte that is
  // ignored, as Framebuffer::read_rgbx gives it); waits only when the queue is full. Throws when the
  // output has already failed.
  virtual void write(const std::vector<std::uint8_t>& rgbx) = 0;
  // The same, but the sink may take the frame's buffer instead of copying it: `rgbx` then holds one of
  // the sink's free buffers, of the same size and with any content (no copy of the frame).
  virtual void take(std::vector<std::uint8_t>& rgbx) { write(rgbx); }
  // Flushes everything and publishes the output under its final name. Throws on any failure, leaving no
  // partial output under the final name.
  virtual void finish() = 0;
};

}  // namespace divesim::render
