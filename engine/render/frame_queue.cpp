#include "render/frame_queue.hpp"

namespace divesim::render {

FrameQueue::FrameQueue(std::size_t capacity, std::size_t frame_bytes)
    : storage_(capacity, Frame(frame_bytes)) {
  for (auto& frame : storage_) free_.push_back(&frame);
}

FrameQueue::Frame* FrameQueue::acquire() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !free_.empty(); });
  Frame* frame = free_.back();
  free_.pop_back();
  return frame;
}

void FrameQueue::submit(Frame* frame) {
  {
    std::lock_guard lock(mutex_);
    queued_.push_back(frame);
  }
  changed_.notify_all();
}

void FrameQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

FrameQueue::Frame* FrameQueue::next() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !queued_.empty() || closed_; });
  if (queued_.empty()) return nullptr;
  Frame* frame = queued_.front();
  queued_.pop_front();
  return frame;
}

void FrameQueue::release(Frame* frame) {
  {
    std::lock_guard lock(mutex_);
    free_.push_back(frame);
  }
  changed_.notify_all();
}

}  // namespace divesim::render
