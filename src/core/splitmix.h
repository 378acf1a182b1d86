// SplitMix64 (Steele, Lea and Flood, 2014): a small generator whose sequence
// is the same on every platform, compiler and thread (the std distributions
// are not), for anything that must come out the same from the same seed:
// synthetic test data, particle emission.
#pragma once

#include <cstdint>

namespace lx {

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // The top 24 bits, for floats.
  uint32_t bits24() { return static_cast<uint32_t>(next() >> 40); }

 private:
  uint64_t s_;
};

}  // namespace lx
