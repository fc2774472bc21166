#include "render/framebuffer.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "render/gl.hpp"

namespace divesim::render {
namespace {

void check_complete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string(what) + " framebuffer incomplete (status 0x" +
                             std::to_string(status) + ")");
  }
}

void make_renderbuffers(int width, int height, int samples, unsigned& fbo, unsigned& color, unsigned& depth) {
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples > 1 ? samples : 1) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("framebuffer size must be positive");
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples_ > max_samples) {
    throw std::runtime_error("MSAA x" + std::to_string(samples_) + " requested but this GL allows at most x" +
                             std::to_string(max_samples));
  }
  make_renderbuffers(width, height, 0, resolved_fbo_, resolved_color_, resolved_depth_);
  check_complete("single-sample");
  if (samples_ > 1) {
    make_renderbuffers(width, height, samples_, msaa_fbo_, msaa_color_, msaa_depth_);
    check_complete("multisample");
  }
  bottom_up_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3U);
}

Framebuffer::~Framebuffer() {
  const unsigned fbos[] = {resolved_fbo_, msaa_fbo_};
  const unsigned rbos[] = {resolved_color_, resolved_depth_, msaa_color_, msaa_depth_};
  for (unsigned fbo : fbos) {
    if (fbo != 0) glDeleteFramebuffers(1, &fbo);
  }
  for (unsigned rbo : rbos) {
    if (rbo != 0) glDeleteRenderbuffers(1, &rbo);
  }
}

void Framebuffer::bind_for_drawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : resolved_fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolve() const {
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_);
}

void Framebuffer::read_rgb(std::vector<std::uint8_t>& rgb) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, bottom_up_.data());
  const auto row = static_cast<std::size_t>(width_) * 3U;
  const auto rows = static_cast<std::size_t>(height_);
  rgb.resize(row * rows);
  for (std::size_t y = 0; y < rows; ++y) {
    std::memcpy(rgb.data() + y * row, bottom_up_.data() + (rows - 1 - y) * row, row);
  }
}

void Framebuffer::blit_to(unsigned target, int target_width, int target_height) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, target_width, target_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

}  // namespace divesim::render
