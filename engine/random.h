#pragma once
// Seeded random numbers for one trial (sensor noise, property randomization).
//
// The generator is always passed in by reference, never global. Bits come from xoshiro256**
// (Blackman & Vigna 2018) seeded through SplitMix64, and the distributions below are written
// out here rather than taken from <random>, so the same seed gives the same numbers with any
// standard library.

#include <cstdint>

namespace griplab::engine {

/// SplitMix64 finalizer (Steele, Lea & Flood 2014): a bijective 64-bit mix.
[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Seed of trial `trial` under `master_seed`: splitmix64(master_seed ^ splitmix64(trial)).
/// Documented in the README; changing it changes every published result.
[[nodiscard]] constexpr std::uint64_t trial_seed(std::uint64_t master_seed, std::uint64_t trial) {
  return splitmix64(master_seed ^ splitmix64(trial));
}

class Rng final {
 public:
  explicit Rng(std::uint64_t seed);

  /// Next 64 random bits.
  std::uint64_t next_u64();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform01();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Standard normal by the Box-Muller transform (no cached second value: one call, two draws).
  double standard_normal();
  /// Normal with the given mean and standard deviation (sigma >= 0).
  double normal(double mean, double sigma);

 private:
  std::uint64_t s_[4];
};

}  // namespace griplab::engine
