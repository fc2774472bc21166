#include "render/uncovered_area.hpp"

#include <algorithm>
#include <utility>

namespace divesim::render {
namespace {

using Span = std::pair<int, int>;  // [first, second)

// The parts of [0, width) outside the spans, in order.
std::vector<Span> gaps(std::vector<Span> spans, int width) {
  std::sort(spans.begin(), spans.end());
  std::vector<Span> out;
  int x = 0;
  for (const auto& [a, b] : spans) {
    if (a > x) out.emplace_back(x, a);
    x = std::max(x, b);
  }
  if (x < width) out.emplace_back(x, width);
  return out;
}

}  // namespace

std::vector<PixelRect> uncovered_area(int width, int height, const std::vector<PixelRect>& covered) {
  std::vector<PixelRect> panels;
  std::vector<int> cuts{0, height};
  for (const PixelRect& r : covered) {  // clipped to the frame
    const int x0 = std::clamp(r.x, 0, width), x1 = std::clamp(r.x + r.width, 0, width);
    const int y0 = std::clamp(r.y, 0, height), y1 = std::clamp(r.y + r.height, 0, height);
    if (x1 <= x0 || y1 <= y0) continue;
    panels.push_back({x0, y0, x1 - x0, y1 - y0});
    cuts.push_back(y0);
    cuts.push_back(y1);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  std::vector<PixelRect> out;
  std::vector<std::size_t> open;  // indices into out of the previous band's pieces, to grow downwards
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const int y0 = cuts[k], y1 = cuts[k + 1];
    std::vector<Span> spans;
    for (const PixelRect& p : panels) {
      if (p.y <= y0 && p.y + p.height >= y1) spans.emplace_back(p.x, p.x + p.width);
    }
    std::vector<std::size_t> now;
    for (const auto& [a, b] : gaps(spans, width)) {
      const auto same = std::find_if(open.begin(), open.end(), [&, a = a, b = b](std::size_t i) {
        return out[i].x == a && out[i].x + out[i].width == b;
      });
      if (same != open.end()) {
        out[*same].height += y1 - y0;
        now.push_back(*same);
      } else {
        out.push_back({a, y0, b - a, y1 - y0});
        now.push_back(out.size() - 1);
      }
    }
    open = std::move(now);
  }
  return out;
}

PixelRect bounding_rect(const std::vector<PixelRect>& rects) {
  if (rects.empty()) return {};
  int x0 = rects.front().x, y0 = rects.front().y, x1 = x0, y1 = y0;
  for (const PixelRect& r : rects) {
    x0 = std::min(x0, r.x);
    y0 = std::min(y0, r.y);
    x1 = std::max(x1, r.x + r.width);
    y1 = std::max(y1, r.y + r.height);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace divesim::render
