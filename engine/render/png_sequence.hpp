// Writes frames as DIR/frame_00000.png, DIR/frame_00001.png, ... on a writer thread (PNG compression is
// slower than rendering). Each file is written under a temporary name and renamed when complete.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>

#include "render/frame_queue.hpp"
#include "render/frame_sink.hpp"

namespace divesim::render {

class PngSequence final : public FrameSink {
 public:
  // Creates dir if needed; throws sim::OutputError when it is not writable.
  PngSequence(std::filesystem::path dir, int width, int height);
  ~PngSequence() override;

  void write(const std::vector<std::uint8_t>& rgbx) override;
  void finish() override;

  static std::string frame_name(std::size_t index);

 private:
  void writer_loop();

  std::filesystem::path dir_;
  int width_, height_;
  FrameQueue queue_;
  std::thread writer_;
  std::size_t submitted_ = 0;
  std::size_t next_index_ = 0;  // writer thread only
  std::atomic<bool> failed_{false};
  std::string failure_;
  bool finished_ = false;
};

}  // namespace divesim::render
