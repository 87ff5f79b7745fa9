// Portable random draws from the learner's seeded engine (same seed → same numbers on every
// platform, unlike the implementation-defined std::*_distribution).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

namespace causact::learning {

/// Uniform in [0, 1): the top 53 bits of one engine output.
inline double drawUniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

/// Uniform in [lo, hi).
inline double drawUniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * drawUniform01(rng);
}

/// Uniform integer in [0, n) by rejection (no modulo bias); n ≥ 1.
inline std::size_t drawIndex(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
  std::uint64_t r;
  do r = rng(); while (r >= limit);
  return static_cast<std::size_t>(r % range);
}

/// Folds v into [lo, hi] by reflection at the bounds (a triangle wave), so large
/// exploration noise stays spread over the range instead of piling up at its ends.
inline double reflectIntoRange(double v, double lo, double hi) {
  const double w = hi - lo;
  if (!(w > 0)) return lo;
  double u = std::fmod(v - lo, 2 * w);
  if (u < 0) u += 2 * w;
  return u <= w ? lo + u : lo + 2 * w - u;
}

}  // namespace causact::learning
