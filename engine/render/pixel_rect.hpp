// A rectangle of whole pixels, top-left origin like ImGui (GL's rows count from the bottom).
#pragma once

namespace divesim::render {

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

}  // namespace divesim::render
