// The offscreen target every frame is drawn into: an RGBA8 + depth framebuffer object, optionally
// multisampled (then resolved into a single-sample one). MSAA is expensive on llvmpipe (its resolve blit;
// platform.md §4), so it is off by default and an option for stills and short videos.
#pragma once

#include <cstdint>
#include <vector>

namespace divesim::render {

class Framebuffer {
 public:
  // samples <= 1: no MSAA. Throws std::runtime_error when the framebuffer is incomplete.
  Framebuffer(int width, int height, int samples);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Binds the (multisampled) draw target and sets the viewport to the whole frame.
  void bind_for_drawing() const;
  // Resolves MSAA into the single-sample buffer (no-op without MSAA) and leaves that one bound.
  void resolve() const;
  // Reads the resolved frame as tightly packed RGB rows, top row first (GL returns bottom-up rows).
  void read_rgb(std::vector<std::uint8_t>& rgb) const;
  // The same as 4 bytes a pixel, RGB and a byte to ignore (whatever alpha the frame holds): what the
  // framebuffer stores, so llvmpipe copies rows instead of repacking every pixel (bench_render
  // Read720p/1 against /0; engine/render/README.md "Speed"). Videos are piped like this.
  void read_rgbx(std::vector<std::uint8_t>& rgbx) const;
  // Copies the resolved frame to another framebuffer (0: a window's back buffer).
  void blit_to(unsigned target, int target_width, int target_height) const;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  int width_, height_, samples_;
  bool pack_invert_;  // GL_MESA_pack_invert in this framebuffer's context
  unsigned resolved_fbo_ = 0, resolved_color_ = 0, resolved_depth_ = 0;
  unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
};

// Reads width x height pixels of the bound read framebuffer (and read buffer) as tightly packed RGB
// rows, top row first.
void read_rgb_top_down(int width, int height, std::vector<std::uint8_t>& rgb);

}  // namespace divesim::render
