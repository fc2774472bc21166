#include "render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

namespace divesim::render {

struct OsmesaContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // w*h*4, bottom-up rows; our FBOs are what actually gets drawn
};

namespace {

GlProc osmesa_proc(const char* name) {
  return OSMesaGetProcAddress(name);
}

}  // namespace

void reserve_cores_for_encoder(int encoder_threads) {
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const int rasteriser_threads = std::max(0, cores - 1 - encoder_threads);
  setenv("LP_NUM_THREADS", std::to_string(rasteriser_threads).c_str(), 0);  // 0: the user's setting wins
}

OsmesaContext::OsmesaContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("OSMesa buffer size must be positive");
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error(
        "OSMesa could not create a GL 3.3 core context (is libosmesa6 from the same Mesa "
        "release as libglapi-mesa? GALLIUM_DRIVER=softpipe is not enough for MSAA)");
  }
  impl_->buffer.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U);
  make_current();
}

OsmesaContext::~OsmesaContext() {
  if (impl_ && impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " buffer");
  }
}

GlProcLoader OsmesaContext::proc_loader() const {
  return &osmesa_proc;
}

}  // namespace divesim::render
