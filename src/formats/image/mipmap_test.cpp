#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "formats/image/image_test_util.h"
#include "formats/image/mipmap.h"

namespace lx::image {
namespace {

Image filled(uint32_t w, uint32_t h, uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
  Image img(w, h);
  for (size_t i = 0; i < img.pixels.size(); i += 4) {
    img.pixels[i] = r;
    img.pixels[i + 1] = g;
    img.pixels[i + 2] = b;
    img.pixels[i + 3] = a;
  }
  return img;
}

Image checkerboard(uint32_t w, uint32_t h) {
  Image img(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint8_t v = ((x + y) & 1) ? 255 : 0;
      uint8_t* p = img.at(x, y);
      p[0] = p[1] = p[2] = p[3] = v;
    }
  return img;
}

// Half the light of white is sRGB 188 (0.5 in linear light encodes to
// 0.7354 * 255 = 187.5); a gamma-blind average would give 128. Alpha is
// averaged as stored: 127.5 rounds to 128.
TEST(Mipmap, CheckerboardAveragesTo188NotTo128) {
  Image one = downsample(checkerboard(2, 2));
  ASSERT_EQ(one.width, 1u);
  ASSERT_EQ(one.height, 1u);
  EXPECT_EQ(one.pixels[0], 188);
  EXPECT_EQ(one.pixels[1], 188);
  EXPECT_EQ(one.pixels[2], 188);
  EXPECT_EQ(one.pixels[3], 128);

  MipChain chain = generate_mips(checkerboard(16, 16));
  ASSERT_EQ(chain.size(), 5u);
  for (size_t i = 1; i < chain.size(); ++i)
    for (size_t k = 0; k < chain.levels[i].pixels.size(); k += 4) {
      ASSERT_EQ(chain.levels[i].pixels[k], 188) << "level " << i;
      ASSERT_EQ(chain.levels[i].pixels[k + 3], 128) << "level " << i;
    }
}

TEST(Mipmap, TransferFunctionsRoundTripEveryCode) {
  for (int v = 0; v < 256; ++v) EXPECT_EQ(linear_to_srgb(srgb_to_linear(static_cast<uint8_t>(v))), v);
  EXPECT_EQ(linear_to_srgb(-1.0f), 0);
  EXPECT_EQ(linear_to_srgb(2.0f), 255);
  // Against the formula evaluated directly, away from exact ties.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    double x = u(rng);
    double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
    double code = s * 255;
    if (std::abs(code - std::floor(code) - 0.5) < 1e-3) continue;
    EXPECT_EQ(linear_to_srgb(static_cast<float>(x)), std::lround(code)) << x;
  }
}

TEST(Mipmap, ConstantImagesStayExactDownTheChain) {
  for (int v : {0, 1, 17, 100, 188, 254, 255}) {
    uint8_t c = static_cast<uint8_t>(v);
    MipChain chain = generate_mips(filled(13, 7, c, c, 255 - c, c));
    ASSERT_EQ(chain.size(), 4u);  // 13x7, 6x3, 3x1, 1x1
    for (const Image& lv : chain.levels)
      for (size_t k = 0; k < lv.pixels.size(); k += 4) {
        ASSERT_EQ(lv.pixels[k], c);
        ASSERT_EQ(lv.pixels[k + 2], 255 - c);
        ASSERT_EQ(lv.pixels[k + 3], c);
      }
  }
}

TEST(Mipmap, ChainSizesIncludingOddAndOneWide) {
  MipChain c = generate_mips(filled(60, 20, 9, 9, 9, 9));
  std::vector<std::pair<uint32_t, uint32_t>> want = {{60, 20}, {30, 10}, {15, 5}, {7, 2}, {3, 1}, {1, 1}};
  ASSERT_EQ(c.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(c.levels[i].width, want[i].first);
    EXPECT_EQ(c.levels[i].height, want[i].second);
  }
  EXPECT_EQ(generate_mips(filled(1, 8, 0, 0, 0, 0)).size(), 4u);
  EXPECT_EQ(generate_mips(filled(1, 1, 0, 0, 0, 0)).size(), 1u);
  EXPECT_EQ(generate_mips(filled(64, 64, 0, 0, 0, 0), 3).size(), 3u);
}

// A 1-wide column halves along its length only: each output is the light
// average of two inputs.
TEST(Mipmap, OneWideAveragesPairs) {
  Image col(1, 4);
  const uint8_t v[4] = {0, 255, 255, 255};
  for (uint32_t y = 0; y < 4; ++y) col.at(0, y)[0] = v[y], col.at(0, y)[3] = 255;
  Image half = downsample(col);
  ASSERT_EQ(half.width, 1u);
  ASSERT_EQ(half.height, 2u);
  EXPECT_EQ(half.at(0, 0)[0], 188);
  EXPECT_EQ(half.at(0, 1)[0], 255);
  EXPECT_EQ(half.at(0, 0)[3], 255);
}

// An odd width's last column is not dropped: 5 -> 2 texels, each covering
// 2.5 source columns (weights 1, 1, 0.5 and 0.5, 1, 1).
TEST(Mipmap, OddSizesUseEverySourceTexel) {
  Image row(5, 1);
  for (uint32_t x = 0; x < 5; ++x) row.at(x, 0)[3] = 255;
  row.at(4, 0)[0] = 255;  // only the last column is lit
  Image half = downsample(row);
  ASSERT_EQ(half.width, 2u);
  EXPECT_EQ(half.at(0, 0)[0], 0);
  EXPECT_EQ(half.at(1, 0)[0], linear_to_srgb(1.0f / 2.5f));

  row.at(4, 0)[0] = 0;
  row.at(2, 0)[0] = 255;  // the middle column is shared half and half
  half = downsample(row);
  EXPECT_EQ(half.at(0, 0)[0], linear_to_srgb(0.5f / 2.5f));
  EXPECT_EQ(half.at(1, 0)[0], linear_to_srgb(0.5f / 2.5f));
}

// Light is conserved: the area-weighted linear sum of a level equals the
// previous level's, up to 8-bit rounding.
TEST(Mipmap, BoxFilterConservesLight) {
  Image src = test::smooth_image(23, 11);
  Image dst = downsample(src);
  ASSERT_EQ(dst.width, 11u);
  ASSERT_EQ(dst.height, 5u);
  for (int c = 0; c < 3; ++c) {
    double a = 0, b = 0;
    for (size_t i = c; i < src.pixels.size(); i += 4) a += srgb_to_linear(src.pixels[i]);
    for (size_t i = c; i < dst.pixels.size(); i += 4) b += srgb_to_linear(dst.pixels[i]);
    a /= 23.0 * 11.0;
    b /= 11.0 * 5.0;
    EXPECT_NEAR(a, b, 0.004) << "channel " << c;
  }
}

}  // namespace
}  // namespace lx::image
