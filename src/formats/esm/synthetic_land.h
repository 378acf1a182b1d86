// Terrain for the synthetic plugin: one height field over the whole world,
// sampled per LAND, so neighbouring cells share their edge vertices exactly.
// Internal to synthetic.cpp.
#pragma once

#include <cstdint>

#include "core/splitmix.h"
#include "formats/esm/land.h"

namespace lx::esm::synthetic {

// The same sequence on every platform (core/splitmix.h).
class Rng {
 public:
  explicit Rng(uint64_t seed) : g_(seed) {}
  uint64_t next() { return g_.next(); }
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(((next() >> 32) * n) >> 32); }
  float unit() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }  // [0, 1)
  float range(float lo, float hi) { return lo + (hi - lo) * unit(); }
  bool chance(float p) { return unit() < p; }

 private:
  SplitMix64 g_;
};

// A hash of a lattice point, for value noise that needs no state.
uint64_t hash3(uint64_t seed, int64_t a, int64_t b, int64_t c);

// The LAND of exterior cell (x, y); `textures` is how many LTEX records
// exist (VTEX values 1..textures name them).
Land make_land(uint64_t seed, int32_t x, int32_t y, uint32_t textures);

}  // namespace lx::esm::synthetic
