#include "trace/light_grid.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "trace/sampler.h"

namespace lx::trace {
namespace {

TEST(LightGrid, ListsEveryLightWhoseSphereHoldsThePoint) {
  std::vector<LightReach> lights;
  for (int i = 0; i < 200; ++i) {
    uint64_t h = mix64(static_cast<uint64_t>(i) + 1);
    glm::vec3 c(float(h & 4095) - 2048.0f, float((h >> 12) & 4095) - 2048.0f, float((h >> 24) & 1023));
    lights.push_back({i, c, 50.0f + float((h >> 40) & 511)});
  }
  LightGrid g(lights);
  EXPECT_GT(g.cell_count(), 1u);
  for (int k = 0; k < 3000; ++k) {
    uint64_t h = mix64(static_cast<uint64_t>(k) + 99999);
    glm::vec3 p(float(h & 8191) - 4096.0f, float((h >> 13) & 8191) - 4096.0f, float((h >> 26) & 2047) - 512.0f);
    auto list = g.query(p);
    EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
    for (const LightReach& l : lights) {
      bool inside = glm::distance(p, l.centre) < l.reach;
      if (inside) {
        EXPECT_TRUE(std::find(list.begin(), list.end(), l.light) != list.end()) << k << " " << l.light;
      }
    }
  }
}

TEST(LightGrid, EmptyAndDegenerate) {
  LightGrid empty;
  EXPECT_TRUE(empty.query({0, 0, 0}).empty());
  std::vector<LightReach> bad = {{0, {0, 0, 0}, 0.0f}, {1, {0, 0, 0}, std::numeric_limits<float>::infinity()},
                                 {2, {1, 1, 1}, 10.0f}};
  LightGrid g(bad);
  auto l = g.query({1, 1, 2});
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0], 2);
  EXPECT_TRUE(g.query({100, 100, 100}).empty());
}

}  // namespace
}  // namespace lx::trace
