// Generates assets/textures/seabed.png: a tileable 512x512 sandy seabed with wave ripples, silt patches
// and scattered pebbles. Deterministic (fixed seed, own uniform transform), so rerunning it reproduces
// the committed file byte for byte:
//   build/<preset>/engine/render/divesim_make_seabed_texture assets/textures/seabed.png
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

namespace {

constexpr int kSize = 512;
constexpr std::uint64_t kSeed = 20140601;  // any fixed value; this one is the thesis' year and month

double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Periodic value noise on a lattice of `cells` per side, smooth (quintic) interpolation.
class TileNoise {
 public:
  TileNoise(int cells, std::mt19937_64& rng)
      : cells_(cells), values_(static_cast<std::size_t>(cells * cells)) {
    for (auto& v : values_) v = uniform(rng);
  }
  double at(double u, double v) const {  // u, v in [0, 1)
    const double x = u * cells_, y = v * cells_;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = fade(x - x0), fy = fade(y - y0);
    const double a = lattice(x0, y0), b = lattice(x0 + 1, y0);
    const double c = lattice(x0, y0 + 1), d = lattice(x0 + 1, y0 + 1);
    return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
  }

 private:
  static double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
  double lattice(int i, int j) const {
    const int w = cells_;
    return values_[static_cast<std::size_t>(((j % w + w) % w) * w + ((i % w + w) % w))];
  }
  int cells_;
  std::vector<double> values_;
};

double fbm(const std::vector<TileNoise>& octaves, double u, double v) {
  double sum = 0, amplitude = 0.5, norm = 0;
  for (const auto& n : octaves) {
    sum += amplitude * n.at(u, v);
    norm += amplitude;
    amplitude *= 0.5;
  }
  return sum / norm;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.png\n", argv[0]);
    return 2;
  }
  std::mt19937_64 rng(kSeed);
  std::vector<TileNoise> detail, patches, warp;
  for (int cells : {8, 16, 32, 64, 128}) detail.emplace_back(cells, rng);
  for (int cells : {2, 4, 8}) patches.emplace_back(cells, rng);
  for (int cells : {4, 8}) warp.emplace_back(cells, rng);

  std::vector<double> height(static_cast<std::size_t>(kSize * kSize));
  std::vector<double> silt(height.size());
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double u = (x + 0.5) / kSize, v = (y + 0.5) / kSize;
      // Ripples: crests across the tile, bent by low-frequency warp (an integer count keeps it tileable).
      const double bend = fbm(warp, u, v) - 0.5;
      const double ripple = 0.5 + 0.5 * std::sin(2.0 * std::numbers::pi * (11.0 * u + 2.0 * v + 1.6 * bend));
      const double grain = fbm(detail, u, v);
      const auto i = static_cast<std::size_t>(y * kSize + x);
      height[i] = 0.55 * std::pow(ripple, 1.6) + 0.45 * grain;
      silt[i] = std::clamp((fbm(patches, u, v) - 0.45) * 3.0, 0.0, 1.0);
    }
  }
  // Pebbles: small dark-grey discs with a lit rim.
  struct Pebble {
    double x, y, r, tone;
  };
  std::vector<Pebble> pebbles;
  for (int k = 0; k < 140; ++k) {
    pebbles.push_back({uniform(rng) * kSize, uniform(rng) * kSize, 1.5 + 4.5 * uniform(rng) * uniform(rng),
                       0.25 + 0.35 * uniform(rng)});
  }

  std::vector<std::uint8_t> rgb(height.size() * 3);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const auto i = static_cast<std::size_t>(y * kSize + x);
      // Light from the upper left: shade by the height gradient (wrapping, so the seams match).
      const double hx = height[static_cast<std::size_t>(y * kSize + (x + 1) % kSize)] -
                        height[static_cast<std::size_t>(y * kSize + (x + kSize - 1) % kSize)];
      const double hy = height[static_cast<std::size_t>(((y + 1) % kSize) * kSize + x)] -
                        height[static_cast<std::size_t>(((y + kSize - 1) % kSize) * kSize + x)];
      const double light = std::clamp(0.82 + 2.2 * (-hx - hy) + 0.25 * (height[i] - 0.5), 0.45, 1.25);
      double r = 0.78, g = 0.71, b = 0.55;  // sand
      const double s = silt[i];
      r += s * (0.46 - r);
      g += s * (0.47 - g);
      b += s * (0.38 - b);
      r *= light;
      g *= light;
      b *= light;
      for (const auto& p : pebbles) {
        double dx = std::abs(x - p.x), dy = std::abs(y - p.y);
        dx = std::min(dx, kSize - dx);
        dy = std::min(dy, kSize - dy);
        const double d = std::hypot(dx, dy) / p.r;
        if (d < 1.0) {
          const double dome = std::sqrt(1.0 - d * d);
          const double tone = p.tone * (0.7 + 0.5 * dome);
          r = tone * 1.02;
          g = tone;
          b = tone * 0.95;
        }
      }
      rgb[3 * i + 0] = static_cast<std::uint8_t>(std::lround(std::clamp(r, 0.0, 1.0) * 255.0));
      rgb[3 * i + 1] = static_cast<std::uint8_t>(std::lround(std::clamp(g, 0.0, 1.0) * 255.0));
      rgb[3 * i + 2] = static_cast<std::uint8_t>(std::lround(std::clamp(b, 0.0, 1.0) * 255.0));
    }
  }
  if (stbi_write_png(argv[1], kSize, kSize, 3, rgb.data(), kSize * 3) == 0) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
