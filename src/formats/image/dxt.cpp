#include "formats/image/dxt.h"

#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <fmt/format.h>

#include "core/error.h"

namespace lx::image {
namespace {

// Each block builds its palettes once (the per-block mode choice is the only
// branch), then every texel is a table look-up: the texel loops have no
// data-dependent branches, so they compile to straight loads and stores.

inline uint32_t load_u16(const uint8_t* p) { return static_cast<uint32_t>(p[0] | (p[1] << 8)); }
inline uint32_t load_u32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline uint64_t load_u64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

inline uint32_t pack(uint32_t r, uint32_t g, uint32_t b) { return r | (g << 8) | (b << 16); }

// The four colours of a colour block, alpha byte 0xFF for DXT1 and 0 for
// DXT3/5 (which OR in their own alpha). DXT3/5 colour blocks are always in
// 4-colour mode whatever the order of c0 and c1. (The DXT1 mode test stays
// a branch: textures keep one mode over whole regions, so it predicts well,
// and computing both modes' entries measured slower.)
template <bool kDxt1>
inline void colour_palette(const uint8_t* b, uint32_t pal[4]) {
  constexpr uint32_t A = kDxt1 ? 0xFF000000u : 0u;
  uint32_t c0 = load_u16(b), c1 = load_u16(b + 2);
  uint32_t r0 = (c0 >> 11) & 31, g0 = (c0 >> 5) & 63, b0 = c0 & 31;
  uint32_t r1 = (c1 >> 11) & 31, g1 = (c1 >> 5) & 63, b1 = c1 & 31;
  r0 = (r0 << 3) | (r0 >> 2), g0 = (g0 << 2) | (g0 >> 4), b0 = (b0 << 3) | (b0 >> 2);
  r1 = (r1 << 3) | (r1 >> 2), g1 = (g1 << 2) | (g1 >> 4), b1 = (b1 << 3) | (b1 >> 2);
  pal[0] = pack(r0, g0, b0) | A;
  pal[1] = pack(r1, g1, b1) | A;
  if (!kDxt1 || c0 > c1) {
    pal[2] = pack((2 * r0 + r1 + 1) / 3, (2 * g0 + g1 + 1) / 3, (2 * b0 + b1 + 1) / 3) | A;
    pal[3] = pack((r0 + 2 * r1 + 1) / 3, (g0 + 2 * g1 + 1) / 3, (b0 + 2 * b1 + 1) / 3) | A;
  } else {
    pal[2] = pack((r0 + r1 + 1) >> 1, (g0 + g1 + 1) >> 1, (b0 + b1 + 1) >> 1) | A;
    pal[3] = 0;  // transparent black
  }
}

// The eight DXT5 alphas, already in the alpha byte's position. DXT5
// encoders pick the alpha mode block by block from the error, so the mode
// test predicts badly: both modes' entries are computed and one is selected
// with a mask.
#if defined(__SSE2__)
inline void alpha_palette(const uint8_t* b, uint32_t ap[8]) {
  // Entry k of each mode is (w0[k] a0 + w1[k] a1 + bias[k]) / d, with the
  // division as a multiply-high: x / 7 == (x * 9363) >> 16 for x < 1792
  // and x / 5 == (x * 13108) >> 16 for x < 1280, which covers every input.
  const __m128i a0 = _mm_set1_epi16(b[0]), a1 = _mm_set1_epi16(b[1]);
  const __m128i v7 = _mm_mulhi_epu16(
      _mm_add_epi16(_mm_add_epi16(_mm_mullo_epi16(a0, _mm_setr_epi16(7, 0, 6, 5, 4, 3, 2, 1)),
                                  _mm_mullo_epi16(a1, _mm_setr_epi16(0, 7, 1, 2, 3, 4, 5, 6))),
                    _mm_set1_epi16(3)),
      _mm_set1_epi16(9363));
  const __m128i v5 = _mm_or_si128(
      _mm_mulhi_epu16(_mm_add_epi16(_mm_add_epi16(_mm_mullo_epi16(a0, _mm_setr_epi16(5, 0, 4, 3, 2, 1, 0, 0)),
                                                  _mm_mullo_epi16(a1, _mm_setr_epi16(0, 5, 1, 2, 3, 4, 0, 0))),
                                    _mm_set1_epi16(2)),
                      _mm_set1_epi16(13108)),
      _mm_setr_epi16(0, 0, 0, 0, 0, 0, 0, 255));
  const __m128i seven = _mm_cmpgt_epi16(a0, a1);
  const __m128i v = _mm_or_si128(_mm_and_si128(seven, v7), _mm_andnot_si128(seven, v5));
  // Each 16-bit entry to the top byte of a 32-bit lane.
  _mm_storeu_si128(reinterpret_cast<__m128i*>(ap), _mm_slli_epi32(_mm_unpacklo_epi16(v, _mm_setzero_si128()), 24));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(ap + 4), _mm_slli_epi32(_mm_unpackhi_epi16(v, _mm_setzero_si128()), 24));
}
#else
inline void alpha_palette(const uint8_t* b, uint32_t ap[8]) {
  const uint32_t a0 = b[0], a1 = b[1];
  const uint32_t seven = 0u - static_cast<uint32_t>(a0 > a1);
  ap[0] = a0 << 24;
  ap[1] = a1 << 24;
  for (uint32_t j = 1; j <= 6; ++j) {
    uint32_t v7 = ((7 - j) * a0 + j * a1 + 3) / 7;
    uint32_t v5 = j <= 4 ? ((5 - j) * a0 + j * a1 + 2) / 5 : (j == 5 ? 0u : 255u);
    ap[j + 1] = ((v7 & seven) | (v5 & ~seven)) << 24;
  }
}
#endif

// Writes one block's 4x4 texels at `out` (rows `stride` bytes apart).
template <BlockFormat F>
inline void write_block(const uint8_t* b, uint8_t* out, size_t stride) {
  uint32_t pal[4];
  if constexpr (F == BlockFormat::Dxt1) {
    colour_palette<true>(b, pal);
    uint32_t idx = load_u32(b + 4);
    for (int y = 0; y < 4; ++y, idx >>= 8) {
      uint32_t row[4] = {pal[idx & 3], pal[(idx >> 2) & 3], pal[(idx >> 4) & 3], pal[(idx >> 6) & 3]};
      std::memcpy(out + y * stride, row, 16);
    }
  } else if constexpr (F == BlockFormat::Dxt3) {
    colour_palette<false>(b + 8, pal);
    uint64_t alpha = load_u64(b);
    uint32_t idx = load_u32(b + 12);
    for (int y = 0; y < 4; ++y, idx >>= 8, alpha >>= 16) {
      uint32_t a = static_cast<uint32_t>(alpha);
      // A 4-bit alpha times 17 is the nibble repeated: (n << 4) | n.
      uint32_t row[4] = {pal[idx & 3] | ((a & 0xF) * 17) << 24, pal[(idx >> 2) & 3] | ((a >> 4 & 0xF) * 17) << 24,
                         pal[(idx >> 4) & 3] | ((a >> 8 & 0xF) * 17) << 24,
                         pal[(idx >> 6) & 3] | ((a >> 12 & 0xF) * 17) << 24};
      std::memcpy(out + y * stride, row, 16);
    }
  } else {
    uint32_t ap[8];
    alpha_palette(b, ap);
    colour_palette<false>(b + 8, pal);
    uint64_t aidx = load_u64(b) >> 16;  // the 48 index bits
    uint32_t idx = load_u32(b + 12);
    for (int y = 0; y < 4; ++y, idx >>= 8, aidx >>= 12) {
      uint32_t row[4] = {pal[idx & 3] | ap[aidx & 7], pal[(idx >> 2) & 3] | ap[(aidx >> 3) & 7],
                         pal[(idx >> 4) & 3] | ap[(aidx >> 6) & 7], pal[(idx >> 6) & 3] | ap[(aidx >> 9) & 7]};
      std::memcpy(out + y * stride, row, 16);
    }
  }
}

template <BlockFormat F>
void decode_level(const uint8_t* blocks, uint32_t width, uint32_t height, uint8_t* out, size_t stride) {
  constexpr size_t B = block_bytes(F);
  const uint32_t bw = (width + 3) / 4, bh = (height + 3) / 4;
  const uint32_t full_cols = width / 4, full_rows = height / 4;
  for (uint32_t by = 0; by < bh; ++by) {
    const uint8_t* src = blocks + static_cast<size_t>(by) * bw * B;
    uint8_t* dst = out + static_cast<size_t>(by) * 4 * stride;
    if (by < full_rows) {
      for (uint32_t bx = 0; bx < full_cols; ++bx) write_block<F>(src + bx * B, dst + bx * 16, stride);
    }
    // Partial blocks (right column, bottom row) go through a scratch block
    // and copy only the texels inside the image.
    const uint32_t first_edge = by < full_rows ? full_cols : 0;
    const uint32_t rows = by < full_rows ? 4 : height - by * 4;
    for (uint32_t bx = first_edge; bx < bw; ++bx) {
      uint8_t tmp[64];
      write_block<F>(src + bx * B, tmp, 16);
      const uint32_t cols = bx < full_cols ? 4 : width - bx * 4;
      for (uint32_t y = 0; y < rows; ++y) std::memcpy(dst + y * stride + bx * 16, tmp + y * 16, cols * 4);
    }
  }
}

}  // namespace

const char* block_format_name(BlockFormat f) {
  switch (f) {
    case BlockFormat::Dxt1: return "DXT1";
    case BlockFormat::Dxt3: return "DXT3";
    case BlockFormat::Dxt5: return "DXT5";
  }
  return "?";
}

uint32_t gl_compressed_format(BlockFormat f) {
  switch (f) {
    case BlockFormat::Dxt1: return 0x83F1;
    case BlockFormat::Dxt3: return 0x83F2;
    case BlockFormat::Dxt5: return 0x83F3;
  }
  return 0;
}

void decode_block(BlockFormat f, const uint8_t* block, uint8_t out[64]) {
  switch (f) {
    case BlockFormat::Dxt1: write_block<BlockFormat::Dxt1>(block, out, 16); break;
    case BlockFormat::Dxt3: write_block<BlockFormat::Dxt3>(block, out, 16); break;
    case BlockFormat::Dxt5: write_block<BlockFormat::Dxt5>(block, out, 16); break;
  }
}

void decode_blocks(BlockFormat f, Bytes blocks, uint32_t width, uint32_t height, uint8_t* out,
                   size_t out_stride) {
  uint64_t need = compressed_size(f, width, height);
  if (blocks.size() < need)
    throw FormatError(fmt::format("{} level {}x{} needs {} bytes of blocks, {} remain", block_format_name(f),
                                  width, height, need, blocks.size()));
  if (width == 0 || height == 0) return;
  switch (f) {
    case BlockFormat::Dxt1: decode_level<BlockFormat::Dxt1>(blocks.data(), width, height, out, out_stride); break;
    case BlockFormat::Dxt3: decode_level<BlockFormat::Dxt3>(blocks.data(), width, height, out, out_stride); break;
    case BlockFormat::Dxt5: decode_level<BlockFormat::Dxt5>(blocks.data(), width, height, out, out_stride); break;
  }
}

Image decode_blocks(BlockFormat f, Bytes blocks, uint32_t width, uint32_t height) {
  uint64_t need = compressed_size(f, width, height);
  if (blocks.size() < need)  // before allocating the output
    throw FormatError(fmt::format("{} level {}x{} needs {} bytes of blocks, {} remain", block_format_name(f),
                                  width, height, need, blocks.size()));
  Image img(width, height);
  decode_blocks(f, blocks, width, height, img.pixels.data(), img.row_bytes());
  return img;
}

}  // namespace lx::image
