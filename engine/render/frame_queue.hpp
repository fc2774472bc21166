// A small bounded pool of frame buffers handed from the render thread to an output thread (encoder pipe or
// PNG writer). The bound keeps memory flat however long the video (frames are streamed, never buffered).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace divesim::render {

class FrameQueue {
 public:
  using Frame = std::vector<std::uint8_t>;

  FrameQueue(std::size_t capacity, std::size_t frame_bytes);

  // Producer: a free buffer of frame_bytes (waits while all are queued or being written).
  Frame* acquire();
  void submit(Frame* frame);
  // No more frames will be submitted.
  void close();

  // Consumer: the oldest submitted frame, or nullptr once closed and drained.
  Frame* next();
  void release(Frame* frame);

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Frame> storage_;
  std::vector<Frame*> free_;
  std::deque<Frame*> queued_;
  bool closed_ = false;
};

}  // namespace divesim::render
