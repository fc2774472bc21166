// Offscreen GL 4.5 core context on Mesa's llvmpipe (no X server, no GPU). Only osmesa_context.cpp sees
// GL/osmesa.h; everything else uses glad through gl.hpp.
#pragma once

#include <memory>
#include <vector>

#include "render/gl_context.hpp"

namespace divesim::render {

// For a process that renders frames while ffmpeg encodes them on `encoder_threads` threads of its own:
// gives llvmpipe the cores left besides those and the drawing thread (LP_NUM_THREADS; 0 on two cores, the
// rasteriser then runs in the drawing thread itself), unless LP_NUM_THREADS is set already. llvmpipe never
// rasterises while the drawing thread issues GL calls (engine/render/README.md "Speed"), so on two cores a
// rasteriser thread only adds its hand-overs and takes the encoder's core. The pixels are the same for
// any count (platform.md §6). Call before the first context is created: Mesa reads it once.
void reserve_cores_for_encoder(int encoder_threads);

class OsmesaContext final : public GlContext {
 public:
  // Creates a core-profile context (3.3 requested; Mesa gives 4.5) with a width x height RGBA buffer.
  // The renderer draws into its own framebuffer objects, so the OSMesa buffer only has to exist.
  // Throws std::runtime_error when OSMesa cannot create the context.
  OsmesaContext(int width, int height);
  ~OsmesaContext() override;

  void make_current() override;
  GlProcLoader proc_loader() const override;
  bool has_window() const override { return false; }
  void present() override {}
  int width() const override { return width_; }
  int height() const override { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_;
  int height_;
};

}  // namespace divesim::render
