#include "scene/scene.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace lx::scene {

TEST(Scene, BoundsCoverTransformedInstancesOfSharedMeshes) {
  Scene s;
  Mesh m;
  m.positions = {{-1, -1, -1}, {1, 1, 1}, {0, 0, 0}};
  m.indices = {0, 1, 2};
  m.compute_bounds();
  s.meshes.push_back(m);
  Instance a;
  a.mesh = 0;
  a.transform = glm::translate(glm::mat4(1.0f), {10, 0, 0});
  Instance b;
  b.mesh = 0;
  b.transform = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  s.instances = {a, b};
  Bounds bb = s.bounds();
  EXPECT_FLOAT_EQ(bb.min.x, -2.0f);
  EXPECT_FLOAT_EQ(bb.max.x, 11.0f);
  EXPECT_FLOAT_EQ(bb.max.z, 2.0f);
  EXPECT_EQ(s.triangle_count(), 2u);
}

TEST(Scene, RotatedBoxBoundsGrow) {
  Bounds b;
  b.add({-1, -1, 0});
  b.add({1, 1, 0});
  Bounds r = b.transformed(glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), {0, 0, 1}));
  EXPECT_NEAR(r.max.x, std::sqrt(2.0f), 1e-5f);
  EXPECT_TRUE(Bounds{}.transformed(glm::mat4(1.0f)).empty());
}

}  // namespace lx::scene
