// The packet path as a whole is held to the one-lane path by
// CameraPacket.EveryLaneIsTheSingleSampleResult (integrator_test.cpp); this
// checks the one helper whose special cases a rendered scene never reaches.
#include "trace/vec8.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "trace/sampler.h"
#include "trace/surface.h"

namespace lx::trace {
namespace {

#ifdef LX_VEC8
LX_VEC8_TARGET void lod_log2_lanes(const float* in, float* out) {
  _mm256_storeu_ps(out, vec8::lod_log2(_mm256_loadu_ps(in)));
}

// Bit for bit surface.h's lod_log2, on random normal floats and on the
// values it hands to std::log2.
TEST(Vec8, LodLog2IsTheScalarOne) {
  if (!vec8::cpu_has_avx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  using L = std::numeric_limits<float>;
  std::vector<float> x = {0.0f, -0.0f, L::denorm_min(), L::min() / 2, L::min(), L::max(), L::infinity(),
                          -L::infinity(), L::quiet_NaN(), -1.0f, 1.0f, 0.5f, 1e-3f, 12345.0f};
  for (uint64_t i = 0; i < 20000; ++i) {
    uint32_t b = static_cast<uint32_t>(mix64(i + 7) >> 32);
    float f;
    std::memcpy(&f, &b, 4);
    x.push_back(f);  // any bit pattern: every sign, exponent and NaN
  }
  while (x.size() % 8) x.push_back(1.0f);
  for (size_t i = 0; i < x.size(); i += 8) {
    float got[8];
    lod_log2_lanes(&x[i], got);
    for (int j = 0; j < 8; ++j) {
      float want = lod_log2(x[i + j]);
      if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(got[j])) << x[i + j];
        continue;
      }
      ASSERT_EQ(std::memcmp(&got[j], &want, 4), 0) << "x " << x[i + j] << ": " << got[j] << " vs " << want;
    }
  }
}
#endif

}  // namespace
}  // namespace lx::trace
