#include "render/png_sequence.hpp"

#include <cstdio>
#include <cstring>
#include <exception>

#include "common/atomic_file.hpp"
#include "render/image_file.hpp"

namespace divesim::render {

PngSequence::PngSequence(std::filesystem::path dir, int width, int height)
    : dir_(std::move(dir)),
      width_(width),
      height_(height),
      queue_(3, static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3U) {
  common::ensure_writable_directory(dir_);
  writer_ = std::thread([this] { writer_loop(); });
}

PngSequence::~PngSequence() {
  if (!finished_) {
    queue_.close();
    if (writer_.joinable()) writer_.join();
  }
}

std::string PngSequence::frame_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%05zu.png", index);
  return name;
}

void PngSequence::writer_loop() {
  while (FrameQueue::Frame* frame = queue_.next()) {
    if (!failed_) {
      try {
        write_png(dir_ / frame_name(next_index_), width_, height_, *frame);
      } catch (const std::exception& e) {
        failure_ = e.what();
        failed_ = true;
      }
    }
    ++next_index_;
    queue_.release(frame);
  }
}

void PngSequence::write(const std::vector<std::uint8_t>& rgbx) {
  if (failed_) throw common::OutputError(failure_);
  FrameQueue::Frame* frame = queue_.acquire();
  if (rgbx.size() != frame->size() / 3U * 4U) {
    queue_.release(frame);
    throw std::invalid_argument("frame size does not match the PNG sequence size");
  }
  // Queued as RGB, which the PNG stores: the fourth byte is not part of the picture.
  const std::size_t pixels = frame->size() / 3U;
  std::uint8_t* out = frame->data();
  for (std::size_t i = 0; i < pixels; ++i) std::memcpy(out + 3U * i, rgbx.data() + 4U * i, 3U);
  queue_.submit(frame);
  ++submitted_;
}

void PngSequence::finish() {
  if (finished_) return;
  finished_ = true;
  queue_.close();
  if (writer_.joinable()) writer_.join();
  if (failed_) throw common::OutputError(failure_);
}

}  // namespace divesim::render
