#include <gtest/gtest.h>

#include "sample/noise.h"

namespace lx::sample {
namespace {

TEST(SampleNoise, PeriodicNoiseWraps) {
  for (int period : {4, 8}) {
    for (float y = 0; y < 4; y += 0.37f)
      for (float x = 0; x < 4; x += 0.29f) {
        float v = value_noise(x, y, 7, period);
        EXPECT_NEAR(value_noise(x + static_cast<float>(period), y, 7, period), v, 1e-5);
        EXPECT_NEAR(value_noise(x, y - static_cast<float>(period), 7, period), v, 1e-5);
        EXPECT_NEAR(fbm(x + static_cast<float>(period), y, 9, 4, period), fbm(x, y, 9, 4, period), 1e-5);
      }
  }
  // Separate periods per axis.
  EXPECT_NEAR(value_noise(1.3f + 8, 2.7f + 2, 3, 8, 2), value_noise(1.3f, 2.7f, 3, 8, 2), 1e-5);
}

TEST(SampleNoise, ValuesStayInRangeAndSpreadOut) {
  double sum = 0;
  float lo = 1, hi = 0;
  constexpr int kN = 4096;
  for (int i = 0; i < kN; ++i) {
    float h = hash01(i, i / 7, 3, 5);
    ASSERT_GE(h, 0.0f);
    ASSERT_LT(h, 1.0f);
    sum += h;
    float f = fbm(static_cast<float>(i) * 0.173f, static_cast<float>(i) * 0.071f, 2, 4);
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  EXPECT_NEAR(sum / kN, 0.5, 0.03);
  EXPECT_GE(lo, 0.0f);
  EXPECT_LT(hi, 1.0f);
  EXPECT_GT(hi - lo, 0.4f);
  // Neighbouring lattice points differ; the seed changes the values.
  EXPECT_NE(hash3(0, 0, 0, 1), hash3(1, 0, 0, 1));
  EXPECT_NE(hash3(0, 0, 0, 1), hash3(0, 0, 0, 2));
}

}  // namespace
}  // namespace lx::sample
