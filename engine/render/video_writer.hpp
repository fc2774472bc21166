// Streams RGBX frames (ffmpeg's rgb0: the fourth byte is ignored, and the same MP4 bytes as from RGB, with
// less repacking in the renderer) into Debian's ffmpeg (libx264, yuv420p) through a pipe, from a writer
// thread with a small bounded queue, so the GL thread renders the next frame while x264 encodes this one.
// ffmpeg writes a temporary file beside the target, renamed on success; on any failure (ffmpeg missing,
// killed, bad exit status, unwritable directory) the temporary is removed and nothing appears under the final
// name.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_queue.hpp"
#include "render/frame_sink.hpp"

namespace divesim::common {
class AtomicFile;
}

namespace divesim::render {

// ffmpeg is not installed (or not runnable): the caller can fall back to PNG frames.
class EncoderUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VideoEncoding {
  std::string ffmpeg = "ffmpeg";    // program name (searched in PATH) or path
  std::string preset = "veryfast";  // x264 preset; see README "Rendering speed" for the choice
  int crf = 20;                     // x264 constant rate factor (lower: better, bigger)
  // x264 threads, pinned: the same input gives the same bytes only for the same thread count (platform.md
  // §6). One: x264 keeps one core while llvmpipe renders on the other, so encoding hides the rendering
  // (engine/render/README.md, "Speed").
  int threads = 1;
};

namespace testing {
struct RenderHooks;  // tests/unit/render/render_hooks.hpp
}

class VideoWriter final : public FrameSink {
 public:
  // Starts ffmpeg. Throws EncoderUnavailable when it cannot be started, std::invalid_argument for odd sizes
  // (yuv420p needs even ones) or a non-positive fps.
  VideoWriter(std::filesystem::path target, int width, int height, double fps,
              const VideoEncoding& encoding = {});
  ~VideoWriter() override;  // without finish(): stops ffmpeg and removes the temporary

  void write(const std::vector<std::uint8_t>& rgbx) override;
  void take(std::vector<std::uint8_t>& rgbx) override;
  void finish() override;

  std::size_t frames_written() const { return frames_; }

 private:
  friend struct testing::RenderHooks;  // the encoder's pid, for tests that kill it

  FrameQueue::Frame* free_frame_for(const std::vector<std::uint8_t>& rgbx);  // checks, then waits for one
  void writer_loop();
  void abort_encoder();
  std::string wait_for_encoder();  // empty when ffmpeg exited 0, else why not

  std::filesystem::path target_;
  std::unique_ptr<common::AtomicFile> temp_;
  std::size_t frame_bytes_;
  FrameQueue queue_;
  int pid_ = -1;
  int stdin_fd_ = -1;
  int stderr_fd_ = -1;
  std::string encoder_log_;
  std::thread writer_, log_reader_;
  std::atomic<bool> failed_{false};
  std::string failure_;
  std::size_t frames_ = 0;
  bool finished_ = false;
};

}  // namespace divesim::render
