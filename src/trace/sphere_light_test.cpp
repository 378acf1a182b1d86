#include "trace/sphere_light.h"

#include <gtest/gtest.h>

#include "trace/sampler.h"

namespace lx::trace {
namespace {

TEST(SphereView, ConeSamplesLieOnTheNearSideWithConstantPdf) {
  glm::vec3 p(0, 0, 0), c(30, 40, 120);
  float r = 25;
  SphereView v(p, c, r, LightSampling::Cone);
  float d = glm::length(c - p);
  float cos_max = std::sqrt(1 - r * r / (d * d));
  EXPECT_NEAR(v.solid_angle(), 2 * kPi * (1 - cos_max), 1e-5f);
  PixelSampler s(0, uint64_t(1), SampleSequence::Sobol);
  for (uint32_t i = 0; i < 256; ++i) {
    SphereSample x = v.sample(s.get2d(dim::light(0, 0), i));
    EXPECT_NEAR(glm::distance(x.point, c), r, 1e-3f);
    EXPECT_GE(glm::dot(x.wi, glm::normalize(c - p)), cos_max - 1e-5f);
    // The visible side: the point's normal faces p.
    EXPECT_LE(glm::dot(glm::normalize(x.point - c), x.wi), 1e-4f);
    EXPECT_FLOAT_EQ(x.pdf, 1 / v.solid_angle());
    EXPECT_FLOAT_EQ(x.weight, 1.0f);
    EXPECT_NEAR(v.pdf(x.wi), x.pdf, 1e-3f * x.pdf);
  }
  EXPECT_EQ(v.pdf(-glm::normalize(c - p)), 0.0f);
}

TEST(SphereView, TaylorBranchForSmallFarLights) {
  glm::vec3 c(0, 0, 10000);
  SphereView v({0, 0, 0}, c, 8, LightSampling::Cone);
  ASSERT_LT(v.sin2_theta_max(), kTaylorSin2);
  EXPECT_NEAR(v.solid_angle(), kPi * 64 / 1e8f, 1e-6f * kPi * 64 / 1e8f * 100);
  for (glm::vec2 u : {glm::vec2(0.01f, 0.3f), glm::vec2(0.5f, 0.5f), glm::vec2(0.999f, 0.9f)}) {
    SphereSample x = v.sample(u);
    EXPECT_NEAR(glm::distance(x.point, c), 8.0f, 2e-3f);
    EXPECT_GT(x.pdf, 0.0f);
  }
}

TEST(SphereView, InsideFallsBackToAreaSampling) {
  glm::vec3 c(0, 0, 0);
  SphereView v({1, 2, 3}, c, 10, LightSampling::Cone);
  EXPECT_TRUE(v.inside());
  EXPECT_FLOAT_EQ(v.solid_angle(), 4 * kPi);
  // The mean of 1/pdf over samples is the solid angle covered, 4 pi.
  PixelSampler s(0, uint64_t(2), SampleSequence::Sobol);
  double sum = 0;
  const int n = 4096;
  for (int i = 0; i < n; ++i) {
    SphereSample x = v.sample(s.get2d(1, static_cast<uint32_t>(i)));
    ASSERT_GT(x.pdf, 0.0f);
    sum += 1.0 / x.pdf;
  }
  EXPECT_NEAR(sum / n, 4 * kPi, 0.02 * 4 * kPi);
}

TEST(SphereView, UniformAreaWastesTheFarSideAndIntegratesTheCone) {
  glm::vec3 p(0, 0, 0), c(0, 0, 50);
  SphereView cone(p, c, 10, LightSampling::Cone), area(p, c, 10, LightSampling::UniformArea);
  PixelSampler s(0, uint64_t(3), SampleSequence::Sobol);
  const int n = 16384;
  int wasted = 0;
  double omega = 0;
  for (int i = 0; i < n; ++i) {
    SphereSample x = area.sample(s.get2d(1, static_cast<uint32_t>(i)));
    if (x.pdf == 0.0f) {
      ++wasted;
      continue;
    }
    omega += 1.0 / x.pdf;
    // Away from the silhouette (where float cosines lose their digits) the
    // density of a direction agrees with the sample's.
    float cos_l = -glm::dot(glm::normalize(x.point - c), x.wi);
    if (cos_l > 0.05f) {
      EXPECT_NEAR(area.pdf(x.wi), x.pdf, 2e-3f * x.pdf);
    }
  }
  // More than half the sphere is hidden from p.
  EXPECT_GT(wasted, n / 2);
  EXPECT_NEAR(omega / n, cone.solid_angle(), 0.01 * cone.solid_angle());
}

TEST(SphereView, PointLightIsADelta) {
  SphereView v({0, 0, 0}, {0, 0, 10}, 0.0f, LightSampling::Cone);
  EXPECT_TRUE(v.point_light());
  SphereSample x = v.sample({0.3f, 0.7f});
  EXPECT_EQ(x.point, glm::vec3(0, 0, 10));
  EXPECT_EQ(x.weight, 1.0f);
  EXPECT_EQ(x.pdf, 0.0f);
}

TEST(SinCos, MatchesTheLibrary) {
  for (int i = 0; i < 4096; ++i) {
    float t = i / 4096.0f + 0.37f / 4096.0f;
    float s, c;
    sincos_2pi(t, s, c);
    EXPECT_NEAR(s, std::sin(2 * 3.14159265358979 * t), 4e-7) << t;
    EXPECT_NEAR(c, std::cos(2 * 3.14159265358979 * t), 4e-7) << t;
  }
  float s, c;
  sincos_2pi(0.99999994f, s, c);
  EXPECT_NEAR(s, 0.0f, 1e-6f);
  EXPECT_NEAR(c, 1.0f, 1e-6f);
}

TEST(IntersectSphere, NearAndFarHits) {
  EXPECT_NEAR(intersect_sphere({0, 0, 0}, {0, 0, 1}, {0, 0, 10}, 2, 0, 100), 8.0f, 1e-5f);
  EXPECT_NEAR(intersect_sphere({0, 0, 10}, {0, 0, 1}, {0, 0, 10}, 2, 0, 100), 2.0f, 1e-5f);  // from inside
  EXPECT_LT(intersect_sphere({0, 0, 0}, {0, 0, 1}, {0, 0, 10}, 2, 0, 5), 0.0f);               // beyond tmax
  EXPECT_LT(intersect_sphere({0, 0, 0}, {1, 0, 0}, {0, 0, 10}, 2, 0, 100), 0.0f);             // miss
}

TEST(Hemisphere, CosineSamplesHaveTheirMean) {
  PixelSampler s(0, uint64_t(4), SampleSequence::Sobol);
  double mean_z = 0;
  const int n = 4096;
  for (int i = 0; i < n; ++i) {
    glm::vec3 d = cosine_hemisphere(s.get2d(1, static_cast<uint32_t>(i)));
    ASSERT_NEAR(glm::length(d), 1.0f, 1e-4f);
    ASSERT_GE(d.z, 0.0f);
    mean_z += d.z;
  }
  EXPECT_NEAR(mean_z / n, 2.0 / 3.0, 0.005);  // E[cos] under cos/pi
  glm::vec3 x, y, z = glm::normalize(glm::vec3(0.3f, -0.5f, -0.8f));
  orthonormal_basis(z, x, y);
  EXPECT_NEAR(glm::dot(x, y), 0, 1e-5f);
  EXPECT_NEAR(glm::dot(x, z), 0, 1e-5f);
  EXPECT_NEAR(glm::length(glm::cross(x, y) - z), 0, 1e-5f);
}

}  // namespace
}  // namespace lx::trace
