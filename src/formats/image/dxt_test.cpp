// The DXT decoder against libsquish (the reference) and against the rules
// of FORMATS.md 4.3 on hand-made blocks.
//
// Tolerance against squish: 1 per channel. Squish truncates interpolated
// values ((2a + b) / 3, (a + b) / 2, (6a + b) / 7); lxengine rounds to
// nearest, so the two differ by at most 1, and only on interpolated
// entries. DXT1/DXT3 alpha has no interpolation and must match exactly.
#include <gtest/gtest.h>
#include <squish.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/error.h"
#include "formats/image/dxt.h"
#include "formats/image/image_test_util.h"

namespace lx::image {
namespace {

constexpr int kSquishTolerance = 1;

int squish_flag(BlockFormat f) {
  return f == BlockFormat::Dxt1 ? squish::kDxt1 : f == BlockFormat::Dxt3 ? squish::kDxt3 : squish::kDxt5;
}

uint16_t c0_of(const uint8_t* colour_block) { return static_cast<uint16_t>(colour_block[0] | colour_block[1] << 8); }
uint16_t c1_of(const uint8_t* colour_block) { return static_cast<uint16_t>(colour_block[2] | colour_block[3] << 8); }

// Decodes `n` random blocks with both decoders; returns the largest
// difference per channel (R, G, B, A).
std::array<int, 4> random_blocks_vs_squish(BlockFormat f, int n, uint32_t seed, int* four_colour, int* three_colour) {
  std::mt19937 rng(seed);
  std::array<int, 4> worst{};
  const size_t B = block_bytes(f);
  for (int k = 0; k < n; ++k) {
    uint8_t block[16];
    for (size_t i = 0; i < B; ++i) block[i] = static_cast<uint8_t>(rng());
    uint8_t* colour = block + (B - 8);
    // Every other block swaps its endpoints so both orders are common.
    if ((k & 1) && c0_of(colour) > c1_of(colour)) std::swap_ranges(colour, colour + 2, colour + 2);
    if (k % 97 == 0) std::memcpy(colour + 2, colour, 2);  // c0 == c1: 3-colour mode for DXT1
    if (c0_of(colour) > c1_of(colour)) ++*four_colour; else ++*three_colour;
    uint8_t ours[64], theirs[64];
    decode_block(f, block, ours);
    squish::Decompress(theirs, block, squish_flag(f));
    for (int i = 0; i < 64; ++i) worst[i % 4] = std::max(worst[i % 4], std::abs(ours[i] - theirs[i]));
  }
  return worst;
}

TEST(Dxt, Dxt1RandomBlocksMatchSquishInBothModes) {
  int four = 0, three = 0;
  auto worst = random_blocks_vs_squish(BlockFormat::Dxt1, 20000, 1, &four, &three);
  EXPECT_GT(four, 4000);
  EXPECT_GT(three, 4000);
  for (int c = 0; c < 3; ++c) EXPECT_LE(worst[c], kSquishTolerance) << "channel " << c;
  EXPECT_EQ(worst[3], 0) << "DXT1 alpha is 0 or 255, never interpolated";
}

TEST(Dxt, Dxt3RandomBlocksMatchSquish) {
  int four = 0, three = 0;
  auto worst = random_blocks_vs_squish(BlockFormat::Dxt3, 20000, 2, &four, &three);
  for (int c = 0; c < 3; ++c) EXPECT_LE(worst[c], kSquishTolerance) << "channel " << c;
  EXPECT_EQ(worst[3], 0) << "DXT3 alpha is explicit";
}

TEST(Dxt, Dxt5RandomBlocksMatchSquish) {
  int four = 0, three = 0;
  auto worst = random_blocks_vs_squish(BlockFormat::Dxt5, 20000, 3, &four, &three);
  for (int c = 0; c < 4; ++c) EXPECT_LE(worst[c], kSquishTolerance) << "channel " << c;
}

// A DXT1 block with c0 <= c1: colour 2 is the midpoint, colour 3 is
// transparent black.
TEST(Dxt, Dxt1ThreeColourModeHasATransparentTexel) {
  // c0 = pure blue (0x001F) < c1 = pure red (0xF800).
  // Texel indices: 0 -> 3, 1 -> 2, 2 -> 0, 3 -> 1, the rest 0.
  uint32_t idx = 3u | 2u << 2 | 0u << 4 | 1u << 6;
  uint8_t block[8] = {0x1F, 0x00, 0x00, 0xF8, static_cast<uint8_t>(idx), 0, 0, 0};
  uint8_t out[64];
  decode_block(BlockFormat::Dxt1, block, out);
  const uint8_t transparent[4] = {0, 0, 0, 0}, mid[4] = {128, 0, 128, 255}, blue[4] = {0, 0, 255, 255},
                red[4] = {255, 0, 0, 255};
  EXPECT_EQ(0, std::memcmp(out + 0, transparent, 4));
  EXPECT_EQ(0, std::memcmp(out + 4, mid, 4));  // (0 + 255 + 1) / 2
  EXPECT_EQ(0, std::memcmp(out + 8, blue, 4));
  EXPECT_EQ(0, std::memcmp(out + 12, red, 4));

  // Equal endpoints are 3-colour mode too (c0 > c1 is false).
  uint8_t equal[8] = {0x1F, 0x00, 0x1F, 0x00, 0x03, 0, 0, 0};
  decode_block(BlockFormat::Dxt1, equal, out);
  EXPECT_EQ(0, std::memcmp(out, transparent, 4));
}

TEST(Dxt, Dxt1FourColourModeIsOpaque) {
  // c0 = red > c1 = blue: index 3 is (c0 + 2 c1) / 3, opaque.
  uint8_t block[8] = {0x00, 0xF8, 0x1F, 0x00, 0x03 | 0x02 << 2, 0, 0, 0};
  uint8_t out[64];
  decode_block(BlockFormat::Dxt1, block, out);
  const uint8_t third[4] = {85, 0, 170, 255}, two_thirds[4] = {170, 0, 85, 255};
  EXPECT_EQ(0, std::memcmp(out, third, 4));
  EXPECT_EQ(0, std::memcmp(out + 4, two_thirds, 4));
  for (int i = 0; i < 16; ++i) EXPECT_EQ(out[i * 4 + 3], 255);
}

// The comparison is unsigned: 0x8000 > 0x7FFF although as i16 it is negative.
TEST(Dxt, Dxt1ComparesEndpointsAsUnsigned) {
  uint8_t block[8] = {0x00, 0x80, 0xFF, 0x7F, 0x03, 0, 0, 0};
  uint8_t out[64];
  decode_block(BlockFormat::Dxt1, block, out);
  EXPECT_EQ(out[3], 255) << "4-colour mode: index 3 is opaque";
}

TEST(Dxt, Dxt5ColourBlockIsAlwaysFourColour) {
  // Alpha 255 everywhere; colour c0 = blue < c1 = red with index 3.
  uint8_t block[16] = {255, 255, 0, 0, 0, 0, 0, 0, 0x1F, 0x00, 0x00, 0xF8, 0x03, 0, 0, 0};
  uint8_t out[64];
  decode_block(BlockFormat::Dxt5, block, out);
  const uint8_t expect[4] = {170, 0, 85, 255};  // (c0 + 2 c1) / 3, not transparent black
  EXPECT_EQ(0, std::memcmp(out, expect, 4));
  decode_block(BlockFormat::Dxt3, block, out);  // same for DXT3 (alpha nibbles 0xF -> 255)
  EXPECT_EQ(0, std::memcmp(out, expect, 4));
}

TEST(Dxt, Dxt5AlphaPalettesInBothModes) {
  for (auto [a0, a1] : {std::pair{200, 20}, std::pair{20, 200}, std::pair{255, 0}, std::pair{7, 7}}) {
    for (uint32_t code = 0; code < 8; ++code) {
      uint64_t bits = 0;
      for (int i = 0; i < 16; ++i) bits |= uint64_t{code} << (3 * i);
      uint8_t block[16] = {static_cast<uint8_t>(a0), static_cast<uint8_t>(a1)};
      for (int i = 0; i < 6; ++i) block[2 + i] = static_cast<uint8_t>(bits >> (8 * i));
      uint8_t out[64];
      decode_block(BlockFormat::Dxt5, block, out);
      double want;
      if (code == 0) want = a0;
      else if (code == 1) want = a1;
      else if (a0 > a1) want = ((8.0 - code) * a0 + (code - 1.0) * a1) / 7.0;
      else if (code <= 5) want = ((6.0 - code) * a0 + (code - 1.0) * a1) / 5.0;
      else want = code == 6 ? 0 : 255;
      for (int i = 0; i < 16; ++i)
        ASSERT_EQ(out[i * 4 + 3], std::lround(want)) << "a0 " << a0 << " a1 " << a1 << " code " << code;
    }
  }
}

TEST(Dxt, Dxt3AlphaIsTheNibbleTimes17) {
  uint8_t block[16] = {};
  for (int i = 0; i < 8; ++i) block[i] = static_cast<uint8_t>((2 * i) | (2 * i + 1) << 4);  // texel t has alpha t
  uint8_t out[64];
  decode_block(BlockFormat::Dxt3, block, out);
  for (int t = 0; t < 16; ++t) EXPECT_EQ(out[t * 4 + 3], t * 17);
}

// Odd sizes against squish::DecompressImage, decoded into a wider buffer so
// that a write outside the image (past a row's end, or below the last row)
// shows up as a changed canary byte.
TEST(Dxt, OddSizesMatchSquishAndStayInsideTheImage) {
  std::mt19937 rng(7);
  for (BlockFormat f : {BlockFormat::Dxt1, BlockFormat::Dxt3, BlockFormat::Dxt5}) {
    for (auto [w, h] : {std::pair{1u, 1u}, {2u, 2u}, {3u, 3u}, {5u, 3u}, {7u, 9u}, {13u, 1u}, {1u, 13u}, {16u, 8u}}) {
      std::vector<uint8_t> blocks(compressed_size(f, w, h));
      for (uint8_t& b : blocks) b = static_cast<uint8_t>(rng());
      const size_t stride = w * 4 + 12;
      std::vector<uint8_t> ours(stride * (h + 2), 0xA5);
      decode_blocks(f, blocks, w, h, ours.data(), stride);
      std::vector<uint8_t> theirs(static_cast<size_t>(w) * h * 4);
      squish::DecompressImage(theirs.data(), static_cast<int>(w), static_cast<int>(h), blocks.data(), squish_flag(f));
      for (uint32_t y = 0; y < h + 2; ++y)
        for (uint32_t x = 0; x < stride; ++x) {
          uint8_t v = ours[y * stride + x];
          if (y < h && x < w * 4)
            ASSERT_LE(std::abs(v - theirs[y * w * 4 + x]), kSquishTolerance)
                << block_format_name(f) << " " << w << "x" << h << " at byte " << x << " row " << y;
          else
            ASSERT_EQ(v, 0xA5) << block_format_name(f) << " " << w << "x" << h << " wrote outside at " << x << ","
                               << y;
        }
    }
  }
}

TEST(Dxt, LevelSizesRoundUpToWholeBlocks) {
  EXPECT_EQ(compressed_size(BlockFormat::Dxt1, 1, 1), 8u);
  EXPECT_EQ(compressed_size(BlockFormat::Dxt1, 5, 3), 16u);
  EXPECT_EQ(compressed_size(BlockFormat::Dxt5, 5, 3), 32u);
  EXPECT_EQ(compressed_size(BlockFormat::Dxt3, 256, 256), 65536u);
  EXPECT_EQ(compressed_size(BlockFormat::Dxt1, 60, 20), 600u);
}

TEST(Dxt, ShortInputIsAFormatError) {
  std::vector<uint8_t> blocks(15);
  EXPECT_THROW(decode_blocks(BlockFormat::Dxt5, blocks, 4, 4), FormatError);
  EXPECT_THROW(decode_blocks(BlockFormat::Dxt1, blocks, 8, 4), FormatError);
  EXPECT_NO_THROW(decode_blocks(BlockFormat::Dxt1, blocks, 4, 4));
}

TEST(Dxt, GlEnums) {
  EXPECT_EQ(gl_compressed_format(BlockFormat::Dxt1), 0x83F1u);
  EXPECT_EQ(gl_compressed_format(BlockFormat::Dxt3), 0x83F2u);
  EXPECT_EQ(gl_compressed_format(BlockFormat::Dxt5), 0x83F3u);
}

}  // namespace
}  // namespace lx::image
