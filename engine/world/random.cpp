#include "world/random.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

namespace divesim::world {

double uniform01(Rng& rng) {
  // The top 53 bits fill a double's mantissa exactly; the half-step offset keeps the value off 0 and 1
  // so that log() in Box-Muller is always finite.
  const std::uint64_t bits = rng() >> 11U;
  return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
}

double uniform_symmetric(Rng& rng) {
  return 2.0 * uniform01(rng) - 1.0;
}

double standard_normal(Rng& rng) {
  const double u1 = uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Rng derive_stream(Rng& parent) {
  const std::uint64_t a = parent();
  const std::uint64_t b = parent();
  std::seed_seq seq{static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(a >> 32U),
                    static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b >> 32U)};
  return Rng(seq);
}

}  // namespace divesim::world
