#include "sample/noise.h"

#include <cmath>

namespace lx::sample {

uint32_t hash3(int32_t x, int32_t y, int32_t z, uint32_t seed) {
  // Each coordinate multiplied by its own odd constant, then a final
  // avalanche (the finaliser of MurmurHash3) so that neighbours differ in
  // every bit.
  uint32_t h = seed * 0x9E3779B9u;
  h ^= static_cast<uint32_t>(x) * 0x85EBCA6Bu;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<uint32_t>(y) * 0xC2B2AE35u;
  h = (h << 17) | (h >> 15);
  h ^= static_cast<uint32_t>(z) * 0x27D4EB2Fu;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

namespace {

int wrap(int v, int period) {
  if (period <= 0) return v;
  int m = v % period;
  return m < 0 ? m + period : m;
}

}  // namespace

float smoothstep(float edge0, float edge1, float x) {
  float t = clamp01((x - edge0) / (edge1 - edge0));
  return t * t * (3 - 2 * t);
}

float value_noise(float x, float y, uint32_t seed, int period, int period_y) {
  if (period_y < 0) period_y = period;
  float fx = std::floor(x), fy = std::floor(y);
  int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  float tx = x - fx, ty = y - fy;
  // Quintic fade: no visible creases at the lattice lines.
  auto fade = [](float t) { return t * t * t * (t * (t * 6 - 15) + 10); };
  tx = fade(tx);
  ty = fade(ty);
  int x0 = wrap(ix, period), x1 = wrap(ix + 1, period), y0 = wrap(iy, period_y), y1 = wrap(iy + 1, period_y);
  float a = hash01(x0, y0, 0, seed), b = hash01(x1, y0, 0, seed);
  float c = hash01(x0, y1, 0, seed), d = hash01(x1, y1, 0, seed);
  return lerp(lerp(a, b, tx), lerp(c, d, tx), ty);
}

float fbm(float x, float y, uint32_t seed, int octaves, int period) {
  float sum = 0, weight = 1, total = 0;
  for (int o = 0; o < octaves; ++o) {
    sum += weight * value_noise(x, y, seed + static_cast<uint32_t>(o) * 1013u, period);
    total += weight;
    x *= 2;
    y *= 2;
    if (period > 0) period *= 2;
    weight *= 0.5f;
  }
  return sum / total * 0.999999f;
}

}  // namespace lx::sample
