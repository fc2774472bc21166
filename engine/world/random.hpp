// Deterministic random transforms on top of std::mt19937_64, whose output sequence the C++ standard
// fixes bit for bit. std::normal_distribution and friends are implementation-defined (another
// standard library gives other noise for the same seed), so every draw in env/ goes through these.
#pragma once

#include <random>

namespace divesim::world {

using Rng = std::mt19937_64;

// Uniform on the open interval (0, 1) with 53-bit resolution; never exactly 0 or 1.
double uniform01(Rng& rng);
// Uniform on (-1, 1).
double uniform_symmetric(Rng& rng);
// Standard normal N(0, 1) by the Box-Muller transform. Uses two uniforms per value (the second
// value of each pair is discarded) so that a draw never depends on an earlier call's cache.
double standard_normal(Rng& rng);
// A child generator seeded from two outputs of the parent through std::seed_seq (also fully specified
// by the standard). Each noise source owns one, so enabling or re-tuning one source never shifts the
// random sequence of another.
Rng derive_stream(Rng& parent);

}  // namespace divesim::world
