#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace ssosil_sim {
namespace detail {

// Distributions built directly on std::mt19937's raw output. The engine's sequence is fixed
// by the standard, while std::uniform_*_distribution and std::normal_distribution are not,
// so these keep episodes identical across standard libraries.

// Uniform in [0, 1) with 53 random bits.
inline double uniform01(std::mt19937& rng) {
  const std::uint64_t hi = rng() >> 5;  // 27 bits
  const std::uint64_t lo = rng() >> 6;  // 26 bits
  return static_cast<double>((hi << 26) | lo) * (1.0 / 9007199254740992.0);
}

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

// Uniform integer in [0, n), n > 0, by rejection (no modulo bias).
inline int uniformInt(std::mt19937& rng, int n) {
  const std::uint32_t range = static_cast<std::uint32_t>(n);
  const std::uint32_t limit = 0xFFFFFFFFu - (0xFFFFFFFFu % range + 1) % range;
  std::uint32_t r;
  do {
    r = rng();
  } while (r > limit);
  return static_cast<int>(r % range);
}

// Standard normal by Box-Muller (one value per call; the pair's second half is dropped to
// keep the generator stateless beyond the engine).
inline double gaussian(std::mt19937& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]: log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace detail
}  // namespace ssosil_sim
