#include "trace/direct.h"

#include <gtest/gtest.h>

#include "trace/sampler.h"

namespace lx::trace {
namespace {

TEST(SampleTerm, IsTheSharedLightTerm) {
  // The area estimator's per-sample term must be lighting.h's light_term.
  for (int i = 0; i < 2000; ++i) {
    uint64_t h = mix64(static_cast<uint64_t>(i) + 7);
    auto f = [&](int k) { return static_cast<float>((h >> (k * 8)) & 255) / 255.0f; };
    scene::PointLight l;
    l.radius = 10.0f + 500.0f * f(0);
    l.color = {f(1), f(2), 0.5f};
    l.flags.negative = (h >> 60) & 1;
    scene::SurfaceColors c{glm::vec3(0.2f), {0.9f, f(3), 0.4f}, glm::vec3(0.0f), 1.0f};
    glm::vec3 p(0.0f), n = glm::normalize(glm::vec3(f(4) - 0.5f, f(5) - 0.5f, 1.0f));
    glm::vec3 y = glm::vec3(f(6) - 0.5f, f(7) - 0.5f, f(4)) * (3.0f * l.radius);
    glm::vec3 to = y - p;
    float d = std::sqrt(glm::dot(to, to));
    for (scene::Attenuation a : {scene::Attenuation::Vanilla, scene::Attenuation::OpenMW, scene::Attenuation::Physical,
                                 scene::Attenuation::InverseSquare}) {
      glm::vec3 want = scene::light_term(l, a, c, y, p, n);
      glm::vec3 got = sample_term(l, a, c, d, to * (1.0f / d), n);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-5f * std::max(1.0f, std::abs(want[k]))) << i;
    }
  }
}

}  // namespace
}  // namespace lx::trace
