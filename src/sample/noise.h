// Deterministic noise for the sample's textures, terrain and scattering: an
// integer hash (no rand(), no global state, the same values everywhere) and
// value noise built on it. Periodic variants tile, for textures that repeat.
#pragma once

#include <cstdint>

namespace lx::sample {

// A well-mixed 32-bit hash of three integers and a seed.
uint32_t hash3(int32_t x, int32_t y, int32_t z, uint32_t seed);
// The hash as a float in [0, 1).
inline float hash01(int32_t x, int32_t y, int32_t z, uint32_t seed) {
  return static_cast<float>(hash3(x, y, z, seed) >> 8) * (1.0f / 16777216.0f);
}

// Value noise in [0, 1): hashed lattice values, smoothly interpolated. With
// a period p > 0 the lattice wraps every p cells on both axes, so the noise
// over [0, p) tiles; `period_y`, when given, is the period along y instead
// (for noise stretched along one axis).
float value_noise(float x, float y, uint32_t seed, int period = 0, int period_y = -1);

// Sum of `octaves` value-noise layers, each twice the frequency and half the
// weight of the one before, normalised to [0, 1). With a period, every
// octave tiles over the base period.
float fbm(float x, float y, uint32_t seed, int octaves, int period = 0);

float smoothstep(float edge0, float edge1, float x);
inline float lerp(float a, float b, float t) { return a + (b - a) * t; }
inline float clamp01(float v) { return v < 0 ? 0 : (v > 1 ? 1 : v); }

}  // namespace lx::sample
