#include "trace/sampler.h"

#include <gtest/gtest.h>

#include <set>

namespace lx::trace {
namespace {

// Every 2^a x 2^b box of area 1/n holds exactly one point.
bool is_net(const std::vector<glm::vec2>& pts) {
  size_t n = pts.size();
  int m = 0;
  while ((size_t(1) << m) < n) ++m;
  for (int a = 0; a <= m; ++a) {
    int nx = 1 << a, ny = 1 << (m - a);
    std::vector<int> count(static_cast<size_t>(nx) * ny, 0);
    for (auto p : pts) {
      int x = std::min(int(p.x * nx), nx - 1), y = std::min(int(p.y * ny), ny - 1);
      if (++count[static_cast<size_t>(y) * nx + x] > 1) return false;
    }
  }
  return true;
}

TEST(Sobol, FirstDimensionsAreTheKnownSequence) {
  // Dimension 0 is the van der Corput sequence; dimension 1 in index (not
  // Gray-code) order starts 0, 1/2, 3/4, 1/4, 5/8, 1/8.
  const double d0[] = {0, 0.5, 0.25, 0.75, 0.125, 0.625};
  const double d1[] = {0, 0.5, 0.75, 0.25, 0.625, 0.125};
  for (uint32_t i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(sobol_dim0(i) / 4294967296.0, d0[i]) << i;
    EXPECT_DOUBLE_EQ(sobol_dim1(i) / 4294967296.0, d1[i]) << i;
  }
}

TEST(Sobol, ByteTablesGiveTheBitwiseProduct) {
  // Every single bit, and hashed 32-bit indices such as scrambling makes.
  for (uint32_t b = 0; b < 32; ++b) EXPECT_EQ(sobol_dim1(1u << b), sobol_dim1_bitwise(1u << b)) << b;
  for (uint32_t i = 0; i < 100000; ++i) {
    uint32_t x = static_cast<uint32_t>(mix64(i));
    ASSERT_EQ(sobol_dim1(x), sobol_dim1_bitwise(x)) << x;
  }
}

TEST(Sobol, OwenScrambleIsABijectionKeepingPrefixes) {
  // Flips may depend only on higher digits: values sharing their top k bits
  // still share them after scrambling.
  for (uint32_t seed : {0u, 1u, 0xdeadbeefu}) {
    std::set<uint32_t> seen;
    for (uint32_t x = 0; x < 4096; ++x) seen.insert(owen_scramble(x << 20, seed) >> 20);
    EXPECT_EQ(seen.size(), 4096u);
    for (uint32_t x = 0; x < 1000; ++x) {
      uint32_t a = x * 2654435761u, b = a ^ 0x0000ffffu;  // same top 16 bits
      EXPECT_EQ(owen_scramble(a, seed) >> 16, owen_scramble(b, seed) >> 16);
    }
  }
}

TEST(PixelSampler, ScrambledBlocksAreNets) {
  for (SampleSequence seq : {SampleSequence::Sobol, SampleSequence::SobolOwen}) {
    PixelSampler s(42, 3u, 7u, seq);
    for (uint32_t id : {dim::kPixel, dim::light(0, 0), dim::light(5, 2)}) {
      auto pair = s.pair(id);
      for (uint32_t n : {4u, 16u, 64u}) {
        for (uint32_t block = 0; block < 3; ++block) {
          std::vector<glm::vec2> pts;
          for (uint32_t i = 0; i < n; ++i) pts.push_back(pair(block * n + i));
          EXPECT_TRUE(is_net(pts)) << "id " << id << " n " << n << " block " << block;
        }
      }
    }
  }
}

TEST(PixelSampler, DeterministicAndDecorrelated) {
  PixelSampler a(1, 10u, 20u, SampleSequence::Sobol), b(1, 10u, 20u, SampleSequence::Sobol);
  PixelSampler other_pixel(1, 11u, 20u, SampleSequence::Sobol), other_seed(2, 10u, 20u, SampleSequence::Sobol);
  int same_pixel = 0, same_seed = 0, same_dim = 0;
  for (uint32_t i = 0; i < 64; ++i) {
    EXPECT_EQ(a.get2d(dim::kPixel, i), b.get2d(dim::kPixel, i));
    same_pixel += a.get2d(dim::kPixel, i) == other_pixel.get2d(dim::kPixel, i);
    same_seed += a.get2d(dim::kPixel, i) == other_seed.get2d(dim::kPixel, i);
    same_dim += a.get2d(dim::light(0, 0), i) == a.get2d(dim::light(1, 0), i);
  }
  EXPECT_LT(same_pixel, 2);
  EXPECT_LT(same_seed, 2);
  EXPECT_LT(same_dim, 2);
}

TEST(PixelSampler, ValuesAreInTheUnitSquareWithTheRightMean) {
  for (SampleSequence seq : {SampleSequence::Sobol, SampleSequence::SobolOwen, SampleSequence::Random}) {
    PixelSampler s(7, 1u, 2u, seq);
    auto pair = s.pair(dim::light(3, 0));
    glm::dvec2 mean(0.0);
    const int n = 4096;
    for (int i = 0; i < n; ++i) {
      glm::vec2 u = pair(static_cast<uint32_t>(i));
      ASSERT_GE(u.x, 0.0f);
      ASSERT_LT(u.x, 1.0f);
      ASSERT_GE(u.y, 0.0f);
      ASSERT_LT(u.y, 1.0f);
      mean += glm::dvec2(u);
    }
    mean /= n;
    EXPECT_NEAR(mean.x, 0.5, 0.02);
    EXPECT_NEAR(mean.y, 0.5, 0.02);
  }
}

}  // namespace
}  // namespace lx::trace
