// The part of a frame that no panel covers, as disjoint rectangles: the scene is scissored to them, so
// that llvmpipe does not bin its triangles into a panel's tiles, where they would only fail the depth test
// block by block (SceneInput::open_areas).
#pragma once

#include <vector>

#include "render/pixel_rect.hpp"

namespace divesim::render {

// Rectangles (top-left origin) that together cover exactly the pixels of the width x height frame outside
// every `covered` one, without overlapping: horizontal bands cut at the panels' top and bottom edges, each
// split around the panels that cross it, and a band's pieces merged with the same pieces of the band above.
std::vector<PixelRect> uncovered_area(int width, int height, const std::vector<PixelRect>& covered);

// The smallest rectangle holding all of them (width and height 0 when there are none).
PixelRect bounding_rect(const std::vector<PixelRect>& rects);

}  // namespace divesim::render
