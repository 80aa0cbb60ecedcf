#pragma once
// splitmix64 (Steele, Lea and Flood 2014), the scene's only source of randomness: no std::
// distributions, whose output differs between standard libraries. Its state only ever adds a
// constant, so the k-th output can be had directly: any sphere of a scene without the others.

#include <cstdint>

namespace bvhlab {

class SplitMix64 {
 public:
  static constexpr uint64_t kGamma = 0x9E3779B97F4A7C15ull;

  explicit constexpr SplitMix64(uint64_t seed) : state_(seed) {}

  /* The generator seeded with `seed` after `k` calls of next(). */
  static constexpr SplitMix64 after(uint64_t seed, uint64_t k) {
    return SplitMix64(seed + k * kGamma);
  }

  constexpr uint64_t next() {
    state_ += kGamma;
    uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /* A float in [0, 1) from the top 24 bits: every value is exact. */
  constexpr float next_float() { return float(next() >> 40) * 0x1p-24f; }

 private:
  uint64_t state_;
};

}  // namespace bvhlab
