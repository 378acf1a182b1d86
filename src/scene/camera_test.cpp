#include "scene/camera.h"

#include <gtest/gtest.h>

namespace lx::scene {

namespace {
Scene room(bool interior) {
  Scene s;
  Mesh m;
  m.positions = {{0, 0, 0}, {2048, 1536, 512}};
  m.indices = {0, 1, 1};
  m.compute_bounds();
  s.meshes.push_back(m);
  s.instances.push_back({0, -1, glm::mat4(1.0f), "", false});
  s.environment.interior = interior;
  return s;
}

bool in_front_and_on_screen(const Camera& c, const glm::vec3& p, float aspect) {
  glm::vec4 clip = projection_matrix(c, aspect) * view_matrix(c) * glm::vec4(p, 1);
  if (clip.w <= 0) return false;
  glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return std::abs(ndc.x) <= 1 && std::abs(ndc.y) <= 1 && ndc.z >= -1 && ndc.z <= 1;
}
}  // namespace

TEST(Camera, InteriorViewIsInsideTheRoomAndSeesItsCentre) {
  Scene s = room(true);
  Camera c = frame_camera(s, View::Auto, 16.0f / 9.0f);
  Bounds b = s.bounds();
  EXPECT_GT(c.position.x, b.min.x);
  EXPECT_LT(c.position.x, b.max.x);
  EXPECT_GT(c.position.z, b.min.z);
  EXPECT_LT(c.position.z, b.max.z);
  EXPECT_TRUE(in_front_and_on_screen(c, b.center(), 16.0f / 9.0f));
}

TEST(Camera, TopViewIsOrthographicAndHoldsTheWholeFloor) {
  Scene s = room(false);
  Camera c = frame_camera(s, View::Top, 16.0f / 9.0f);
  EXPECT_TRUE(c.orthographic);
  for (glm::vec3 corner : {glm::vec3{0, 0, 0}, glm::vec3{2048, 1536, 0}, glm::vec3{0, 1536, 512}})
    EXPECT_TRUE(in_front_and_on_screen(c, corner, 16.0f / 9.0f));
}

TEST(Camera, ExteriorViewFromAboveAndToTheSide) {
  Scene s = room(false);
  Camera c = frame_camera(s, View::Auto, 1.5f);
  EXPECT_GT(c.position.z, 512.0f);
  EXPECT_LT(c.position.y, 0.0f);
  EXPECT_TRUE(in_front_and_on_screen(c, s.bounds().center(), 1.5f));
}

}  // namespace lx::scene
