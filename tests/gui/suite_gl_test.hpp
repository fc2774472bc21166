// A test fixture whose OSMesa context lives for the test suite and is destroyed before exit:
// destroyed from an exit handler (as the renderer tests' shared one is), OSMesa reads state its own
// exit handlers have already freed.
#pragma once

#include <gtest/gtest.h>

#include "render/gl_loader.hpp"
#include "render/osmesa_context.hpp"

namespace divesim::gui {

class SuiteGlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gl_ = new render::OsmesaContext(64, 64);
    render::load_gl(*gl_);
  }
  static void TearDownTestSuite() {
    delete gl_;
    gl_ = nullptr;
  }
  inline static render::OsmesaContext* gl_ = nullptr;
};

}  // namespace divesim::gui
