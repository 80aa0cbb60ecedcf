#pragma once
// splitmix64 (Steele, Lea and Flood 2014), the scene's only source of randomness: no std::
// distributions, whose output differs between standard libraries.

#include <cstdint>

namespace bvhlab {

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(uint64_t seed) : state_(seed) {}

  constexpr uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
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
