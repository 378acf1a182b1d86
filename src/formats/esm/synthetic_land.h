// Terrain for the synthetic plugin: one height field over the whole world,
// sampled per LAND, so neighbouring cells share their edge vertices exactly.
// Internal to synthetic.cpp.
#pragma once

#include <cstdint>

#include "formats/esm/land.h"

namespace lx::esm::synthetic {

// splitmix64: the same sequence on every platform (std distributions are not).
class Rng {
 public:
  explicit Rng(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(((next() >> 32) * n) >> 32); }
  float unit() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }  // [0, 1)
  float range(float lo, float hi) { return lo + (hi - lo) * unit(); }
  bool chance(float p) { return unit() < p; }

 private:
  uint64_t s_;
};

// A hash of a lattice point, for value noise that needs no state.
uint64_t hash3(uint64_t seed, int64_t a, int64_t b, int64_t c);

// The LAND of exterior cell (x, y); `textures` is how many LTEX records
// exist (VTEX values 1..textures name them).
Land make_land(uint64_t seed, int32_t x, int32_t y, uint32_t textures);

}  // namespace lx::esm::synthetic
