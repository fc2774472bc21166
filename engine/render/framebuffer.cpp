#include "render/framebuffer.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "render/gl.hpp"

namespace divesim::render {
namespace {

// GL_MESA_pack_invert (every Mesa driver: OSMesa, and GLX under Xvfb or on a Mesa desktop) makes
// glReadPixels return the rows top first, which spares copying the frame a second time to flip it
// (2.7 MB at 720p, every video frame). Not in glad's core-only loader, hence the enum's value here.
constexpr GLenum kPackInvertMesa = 0x8758;

// Asked of the current context: a process may hold contexts of different drivers (the window test
// compares a GLFW window with OSMesa). A Framebuffer asks once, in the context it belongs to.
bool has_pack_invert() {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (name != nullptr && std::strcmp(name, "GL_MESA_pack_invert") == 0) return true;
  }
  return false;
}

// The bound read framebuffer as RGB (3 bytes a pixel) or RGBA (4) rows, top row first.
void read_rows_top_down(int width, int height, std::size_t channels, bool pack_invert,
                        std::vector<std::uint8_t>& pixels) {
  const auto row = static_cast<std::size_t>(width) * channels;
  const auto rows = static_cast<std::size_t>(height);
  const GLenum format = channels == 4 ? GL_RGBA : GL_RGB;
  pixels.resize(row * rows);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (pack_invert) {
    glPixelStorei(kPackInvertMesa, GL_TRUE);
    glReadPixels(0, 0, width, height, format, GL_UNSIGNED_BYTE, pixels.data());
    glPixelStorei(kPackInvertMesa, GL_FALSE);
    return;
  }
  std::vector<std::uint8_t> bottom_up(pixels.size());
  glReadPixels(0, 0, width, height, format, GL_UNSIGNED_BYTE, bottom_up.data());
  for (std::size_t y = 0; y < rows; ++y) {
    std::memcpy(pixels.data() + y * row, bottom_up.data() + (rows - 1 - y) * row, row);
  }
}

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
    : width_(width), height_(height), samples_(samples > 1 ? samples : 1), pack_invert_(has_pack_invert()) {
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
  read_rows_top_down(width_, height_, 3, pack_invert_, rgb);
}

void Framebuffer::read_rgbx(std::vector<std::uint8_t>& rgbx) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  read_rows_top_down(width_, height_, 4, pack_invert_, rgbx);
}

void read_rgb_top_down(int width, int height, std::vector<std::uint8_t>& rgb) {
  read_rows_top_down(width, height, 3, has_pack_invert(), rgb);
}

void Framebuffer::blit_to(unsigned target, int target_width, int target_height) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, target_width, target_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

}  // namespace divesim::render
