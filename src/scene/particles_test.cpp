#include "scene/particles.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace lx::scene {
namespace {

Scene one_set(const glm::mat4& transform) {
  Scene s;
  Material m;
  m.alpha_mode = AlphaMode::Blend;
  s.materials.push_back(m);
  Particles p;
  p.material = 0;
  p.transform = transform;
  p.positions = {{0, 0, 0}, {0, 50, 0}, {10, 20, 5}};
  p.sizes = {1, 2, 3};
  p.colors = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 0.25f}};
  p.source = "mist";
  s.particles.push_back(p);
  return s;
}

Camera camera_at(glm::vec3 eye, glm::vec3 target) {
  Camera c;
  c.position = eye;
  c.target = target;
  return c;
}

TEST(BakeParticles, QuadsFaceTheCameraAtTheirSizes) {
  Scene s = one_set(glm::scale(glm::translate(glm::mat4(1.0f), {100, 0, 0}), glm::vec3(2.0f)));
  Camera cam = camera_at({100, -300, 40}, {100, 0, 0});
  ASSERT_EQ(bake_particles(s, cam), 3u);
  EXPECT_TRUE(s.particles.empty());
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_EQ(s.instances[0].material, 0);
  EXPECT_EQ(s.instances[0].source, "mist");
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.positions.size(), 12u);
  ASSERT_EQ(m.indices.size(), 18u);
  ASSERT_EQ(m.colors.size(), 12u);
  ASSERT_EQ(m.uvs.size(), 1u);
  glm::vec3 forward = glm::normalize(cam.target - cam.position);
  float last_depth = 1e30f;
  for (size_t q = 0; q < 3; ++q) {
    const uint32_t* t = &m.indices[q * 6];
    glm::vec3 centre(0.0f);
    for (int k = 0; k < 4; ++k) centre += m.positions[q * 4 + k] * 0.25f;
    // Both triangles wind counter-clockwise seen from the camera.
    for (int tri = 0; tri < 2; ++tri) {
      glm::vec3 a = m.positions[t[tri * 3]], b = m.positions[t[tri * 3 + 1]], c = m.positions[t[tri * 3 + 2]];
      glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
      EXPECT_GT(glm::dot(n, glm::normalize(cam.position - centre)), 0.9f);
      EXPECT_NEAR(glm::dot(n, -forward), 1.0f, 1e-5f);  // in the view plane
    }
    // Far to near.
    float depth = glm::dot(centre - cam.position, forward);
    EXPECT_LE(depth, last_depth);
    last_depth = depth;
    // Side = 2 · size · scale: sizes 1, 2, 3 at scale 2 give sides 4, 8, 12.
    float side = glm::length(m.positions[q * 4 + 1] - m.positions[q * 4]);
    EXPECT_TRUE(std::fabs(side - 4) < 1e-3f || std::fabs(side - 8) < 1e-3f || std::fabs(side - 12) < 1e-3f) << side;
    EXPECT_FLOAT_EQ(m.uvs[0][q * 4].y, 1);
    EXPECT_FLOAT_EQ(m.uvs[0][q * 4 + 2].x, 1);
  }
  // The particle at (0, 50, 0) is farthest from this camera: drawn first,
  // at (100, 100, 0) in the world, green, half transparent, side 8.
  glm::vec3 first(0.0f);
  for (int k = 0; k < 4; ++k) first += m.positions[k] * 0.25f;
  EXPECT_NEAR(first.y, 100, 1e-3);
  EXPECT_FLOAT_EQ(m.colors[0].g, 1);
  EXPECT_FLOAT_EQ(m.colors[0].a, 0.5f);
  EXPECT_FALSE(m.bounds.empty());
}

TEST(BakeParticles, LookingStraightDownStillMakesSquares) {
  Scene s = one_set(glm::mat4(1.0f));
  ASSERT_EQ(bake_particles(s, camera_at({0, 0, 500}, {0, 0, 0})), 3u);
  for (const glm::vec3& p : s.meshes[0].positions) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
  const Mesh& m = s.meshes[0];
  glm::vec3 n = glm::cross(m.positions[1] - m.positions[0], m.positions[2] - m.positions[0]);
  EXPECT_GT(n.z, 0);  // towards the camera above
}

TEST(BakeParticles, BadParticlesAndSetsAreLeftOut) {
  Scene s = one_set(glm::mat4(1.0f));
  s.particles[0].sizes[0] = 0;
  s.particles[0].positions[1].x = std::nanf("");
  s.particles[0].sizes.push_back(5);  // more sizes than positions: the shorter array counts
  EXPECT_EQ(bake_particles(s, camera_at({0, -100, 0}, {0, 0, 0})), 1u);
  EXPECT_EQ(s.meshes[0].positions.size(), 4u);

  Scene bad = one_set(glm::mat4(1.0f));
  bad.particles[0].material = 7;  // no such material
  EXPECT_EQ(bake_particles(bad, camera_at({0, -100, 0}, {0, 0, 0})), 0u);
  EXPECT_TRUE(bad.instances.empty());

  Scene empty = one_set(glm::mat4(1.0f));
  empty.particles[0].positions.clear();
  EXPECT_EQ(bake_particles(empty, camera_at({0, -100, 0}, {0, 0, 0})), 0u);
  EXPECT_TRUE(empty.meshes.empty());
}

}  // namespace
}  // namespace lx::scene
