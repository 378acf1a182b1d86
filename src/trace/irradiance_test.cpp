// The sampling formulas against the closed form: a sphere light of radiance
// L over a diffuse plane, nothing in between. Seen from a point whose normal
// makes angle theta with the direction to the centre, with the sphere fully
// above the horizon, E = pi L sin^2(theta_max) cos(theta).
#include <gtest/gtest.h>

#include <cmath>

#include "trace/test_scenes.h"
#include "trace/trace.h"

namespace lx::trace {
namespace {

using namespace testing;

constexpr float kL = 2.0f;  // radiance (the light's colour)

scene::Scene plane_and_light(glm::vec3 centre, float r) {
  scene::Scene s;
  int floor = add_mesh(s, quad({-5000, -5000, 0}, {10000, 0, 0}, {0, 10000, 0}, "floor"));
  place(s, floor, add_material(s, scene::Material{}));
  s.lights.push_back(light(centre, glm::vec3(kL), 1000.0f, r));
  return s;
}

double closed_form(glm::vec3 p, glm::vec3 c, float r) {
  glm::dvec3 d = glm::dvec3(c) - glm::dvec3(p);
  double dist = glm::length(d);
  double sin2 = (r / dist) * (r / dist);
  double cos_t = d.z / dist;
  EXPECT_GT(std::acos(cos_t) + std::asin(std::sqrt(sin2)), 0.0);
  EXPECT_LT(std::acos(cos_t) + std::asin(std::sqrt(sin2)), 3.14159265 / 2) << "not fully above the horizon";
  return 3.14159265358979 * kL * sin2 * cos_t;
}

TEST(Irradiance, ConeSamplingMatchesTheClosedForm) {
  const glm::vec3 c(0, 0, 100);
  const float r = 20;
  scene::Scene s = plane_and_light(c, r);
  Tracer t(s, {});
  TraceOptions o;
  o.light_samples = 256;
  // On axis, off axis, steep, and far enough for the Taylor branch.
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(60, 0, 0), glm::vec3(150, 80, 0), glm::vec3(-300, 250, 0),
                      glm::vec3(1500, 0, 0)}) {
    double want = closed_form(p, c, r);
    glm::vec3 e = t.irradiance(p, {0, 0, 1}, 0, o, 1);
    EXPECT_NEAR(e.r, want, 0.01 * want) << p.x << "," << p.y;
    EXPECT_FLOAT_EQ(e.r, e.g);
  }
}

TEST(Irradiance, FromInsideTheSphereEveryUpwardDirectionSeesIt) {
  // On the plane, inside a sphere that the plane cuts: E = pi L.
  scene::Scene s = plane_and_light({0, 0, 10}, 20);
  Tracer t(s, {});
  TraceOptions o;
  o.light_samples = 16384;
  glm::vec3 e = t.irradiance({0, 0, 0}, {0, 0, 1}, 0, o, 2);
  EXPECT_NEAR(e.r, 3.14159265 * kL, 0.01 * 3.14159265 * kL);
}

TEST(Irradiance, UniformAreaHasTheSameMeanAndMoreVariance) {
  const glm::vec3 c(0, 0, 100);
  const float r = 20;
  scene::Scene s = plane_and_light(c, r);
  Tracer t(s, {});
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(150, 80, 0)}) {
    double want = closed_form(p, c, r);
    auto stats = [&](LightSampling m, SampleSequence q, int n) {
      TraceOptions o;
      o.light_sampling = m;
      o.sequence = q;
      o.light_samples = n;
      std::vector<float> v;
      double mean = t.irradiance(p, {0, 0, 1}, 0, o, 3, &v).r;
      double var = 0;
      for (float x : v) var += (x - mean) * (x - mean);
      return std::pair(mean, var / (v.size() - 1));
    };
    auto [cone_mean, cone_var] = stats(LightSampling::Cone, SampleSequence::Random, 4096);
    auto [area_mean, area_var] = stats(LightSampling::UniformArea, SampleSequence::Random, 65536);
    double area_se = std::sqrt(area_var / 65536), cone_se = std::sqrt(cone_var / 4096);
    EXPECT_NEAR(cone_mean, want, 4 * cone_se + 1e-4 * want);
    EXPECT_NEAR(area_mean, want, 4 * area_se);
    EXPECT_LT(area_se / want, 0.02);
    // Per sample, uniform area is far noisier (RENDERING-NOTES.md: ~10^4x
    // in variance on axis at d/r = 5).
    EXPECT_GT(area_var, 100 * cone_var);
  }
}

TEST(Irradiance, AnOccluderInBetweenBlocksIt) {
  scene::Scene s = plane_and_light({0, 0, 100}, 20);
  int plate = add_mesh(s, quad({-100, -100, 50}, {200, 0, 0}, {0, 200, 0}, "plate"));
  place(s, plate, 0);
  Tracer t(s, {});
  TraceOptions o;
  o.light_samples = 64;
  EXPECT_EQ(t.irradiance({0, 0, 0}, {0, 0, 1}, 0, o, 4).r, 0.0f);
  o.shadows = Shadows::None;
  EXPECT_GT(t.irradiance({0, 0, 0}, {0, 0, 1}, 0, o, 4).r, 0.0f);
  EXPECT_THROW(t.irradiance({0, 0, 0}, {0, 0, 1}, 5, o, 4), Error);
}

}  // namespace
}  // namespace lx::trace
