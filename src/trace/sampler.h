// Per-pixel sample streams. Every number a pixel uses is a pure function of
// (seed, pixel, dimension, index), so an image does not depend on how tiles
// are spread over threads, and no generator state is shared.
//
// The default sequence is the 2D Sobol (0,2)-sequence (dimensions 0 and 1),
// its indices shuffled per pixel and dimension pair by the hash-based
// nested uniform scramble of Burley, "Practical Hash-based Owen Scrambling"
// (JCGT 9(4), 2020), and its coordinates scrambled by a random XOR (a
// digital shift). SobolOwen Owen-scrambles the coordinates too: a little
// less error for about 10% more time per light sample. Either way each 2D
// dimension pair gets its own seeds, so pairs are independent, and each
// keeps the (0,m,2)-net property: any aligned block of 2^m indices puts one
// point in every 2^a x 2^b elementary box of area 2^-m. That is what makes
// a penumbra converge at about N^-0.75 instead of N^-0.5 (Mitchell 1996).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace lx::trace {

enum class SampleSequence { Sobol, SobolOwen, Random };

// 64-bit finaliser (splitmix64's); good avalanche, cheap.
inline uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}
inline uint64_t hash_combine(uint64_t a, uint64_t b) { return mix64(a ^ (b + 0x9e3779b97f4a7c15ull + (a << 6) + (a >> 2))); }

inline uint32_t reverse_bits(uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  return __builtin_bswap32(x);
}

// Sobol dimension 0 (the van der Corput sequence) and dimension 1, as
// 32-bit fixed-point fractions.
inline uint32_t sobol_dim0(uint32_t index) { return reverse_bits(index); }
constexpr uint32_t sobol_dim1_bitwise(uint32_t index) {
  // Dimension 1's generator matrix is the upper-triangular Pascal matrix
  // mod 2: column k is v_k with v_0 = 1/2 and v_k = v_{k-1} ^ (v_{k-1} >> 1).
  uint32_t result = 0;
  uint32_t v = 0x80000000u;
  for (; index; index >>= 1, v ^= v >> 1) result ^= v & (0u - (index & 1u));
  return result;
}
// The product is linear over GF(2), so it is the XOR of the products of the
// index's four bytes: four lookups in tables made at compile time, where the
// loop above runs once per bit of a scrambled (full 32-bit) index.
struct SobolDim1Tables {
  uint32_t t[4][256];
  constexpr SobolDim1Tables() : t{} {
    for (uint32_t b = 0; b < 4; ++b)
      for (uint32_t i = 0; i < 256; ++i) t[b][i] = sobol_dim1_bitwise(i << (8 * b));
  }
};
inline constexpr SobolDim1Tables kSobolDim1{};
inline uint32_t sobol_dim1(uint32_t index) {
  return kSobolDim1.t[0][index & 0xffu] ^ kSobolDim1.t[1][(index >> 8) & 0xffu] ^
         kSobolDim1.t[2][(index >> 16) & 0xffu] ^ kSobolDim1.t[3][index >> 24];
}

// Burley's nested uniform scramble: an Owen scramble of the bits of x taken
// from the most significant down, driven by a hash of seed.
inline uint32_t owen_scramble(uint32_t x, uint32_t seed) {
  // Work on the reversed bits: adding the seed and xor-ing with products by
  // even constants lets every bit depend only on the bits below it, which
  // (reversed back) is a scramble where each digit's flip depends only on
  // the digits above it, as an Owen scramble needs.
  x = reverse_bits(x);
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverse_bits(x);
}

// [0, 1) from 32 fixed-point bits, never rounding up to 1.
inline float to_unit(uint32_t bits) {
  float f = static_cast<float>(bits >> 8) * (1.0f / 16777216.0f);
  return f;
}

// Dimension identifiers: what a pair of numbers is for. Distinct ids give
// independent scrambles.
namespace dim {
constexpr uint32_t kPixel = 1;
constexpr uint32_t kBsdf = 2;  // + 16 * bounce
inline uint32_t light(uint32_t light_index, uint32_t bounce) { return 0x1000u + light_index * 16u + bounce; }
inline uint32_t bsdf(uint32_t bounce) { return kBsdf + 16u * bounce; }
// Which light a shadow ray goes to (TraceOptions::light_pick One).
inline uint32_t light_pick(uint32_t bounce) { return 3u + 16u * bounce; }
}  // namespace dim

// The stream of one pixel. Copyable and tiny; make one per pixel.
class PixelSampler {
 public:
  PixelSampler() = default;
  PixelSampler(uint64_t seed, uint32_t x, uint32_t y, SampleSequence seq)
      : base_(hash_combine(column_key(seed, x), y)), seq_(seq) {}
  // The same stream from its column's key: a block of pixels hashes each
  // column once instead of three times per pixel.
  static uint64_t column_key(uint64_t seed, uint32_t x) { return hash_combine(mix64(seed), x); }
  static PixelSampler in_column(uint64_t column, uint32_t y, SampleSequence seq) {
    PixelSampler p;
    p.base_ = hash_combine(column, y);
    p.seq_ = seq;
    return p;
  }
  // A free-standing stream (tests, probes) keyed by one number.
  PixelSampler(uint64_t seed, uint64_t stream, SampleSequence seq)
      : base_(hash_combine(mix64(seed ^ 0x5bd1e995u), stream)), seq_(seq) {}

  // The index-th point of the 2D sequence for dimension `id`. For Sobol,
  // indices [k*2^m, (k+1)*2^m) form a stratified set for every k.
  glm::vec2 get2d(uint32_t id, uint32_t index) const;

  // A pair scrambler bound to one dimension, so that a loop over many
  // indices hashes the seeds once.
  class Pair {
   public:
    glm::vec2 operator()(uint32_t index) const {
      if (seq_ == SampleSequence::Random) {
        uint64_t h = hash_combine(random_, index);
        return {to_unit(static_cast<uint32_t>(h)), to_unit(static_cast<uint32_t>(h >> 32))};
      }
      // The shuffle maps each aligned block of 2^m indices onto an aligned
      // block, so a prefix (or a block) of the shuffled sequence is still a net.
      uint32_t i = owen_scramble(index, shuffle_);
      if (seq_ == SampleSequence::SobolOwen)
        return {to_unit(owen_scramble(sobol_dim0(i), sx_)), to_unit(owen_scramble(sobol_dim1(i), sy_))};
      return {to_unit(sobol_dim0(i) ^ sx_), to_unit(sobol_dim1(i) ^ sy_)};
    }

   private:
    friend class PixelSampler;
    uint32_t shuffle_ = 0, sx_ = 0, sy_ = 0;
    uint64_t random_ = 0;
    SampleSequence seq_ = SampleSequence::Sobol;
  };
  Pair pair(uint32_t id) const;

 private:
  uint64_t base_ = 0;
  SampleSequence seq_ = SampleSequence::Sobol;
};

}  // namespace lx::trace
