#include "scene/camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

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

namespace lx::scene {
namespace {

// A showcase cell: ten boxes around (30000, 500), two far away at the
// origin, the whole 30,000 units apart, with the fog of a dark interior.
Scene showcase() {
  Scene s;
  Mesh m;
  m.positions = {{-32, -32, 0}, {32, 32, 64}};
  m.indices = {0, 1, 1};
  m.compute_bounds();
  s.meshes.push_back(m);
  auto place = [&](glm::vec3 p) {
    Instance i;
    i.mesh = 0;
    i.transform = glm::translate(glm::mat4(1.0f), p);
    s.instances.push_back(i);
    s.instances.push_back(i);  // a model of two shapes: still one object
  };
  for (int k = 0; k < 10; ++k) place({30000.0f + 150.0f * (k % 5), 500.0f + 200.0f * (k / 5), 0});
  place({0, 0, 0});
  place({300, 0, 0});
  s.environment.interior = true;
  s.environment.fog = true;
  s.environment.fog_start = 0;
  s.environment.fog_end = 7168;
  return s;
}

TEST(Camera, AHugeInteriorIsFramedOnItsDensestCluster) {
  Scene s = showcase();
  Framing f;
  Camera c = frame_camera(s, View::Auto, 16.0f / 9.0f, &f);
  EXPECT_TRUE(f.cluster);
  EXPECT_EQ(f.objects, 10u);
  EXPECT_EQ(f.total, 12u);
  EXPECT_NE(f.description.find("10 of 12"), std::string::npos) << f.description;
  // Every box of the cluster is on screen, and the camera stands well inside
  // the fog's reach of them.
  for (int k = 0; k < 10; ++k)
    EXPECT_TRUE(in_front_and_on_screen(c, {30000.0f + 150.0f * (k % 5), 500.0f + 200.0f * (k / 5), 32}, 16.0f / 9.0f))
        << k;
  EXPECT_LT(glm::distance(c.position, f.shown.center()), 7168 / 3.0f + 100);
  EXPECT_FALSE(in_front_and_on_screen(c, {0, 0, 32}, 16.0f / 9.0f));
}

TEST(Camera, ARoomThatFitsTheFogKeepsTheWholeRoomView) {
  Scene s = room(true);
  Framing f;
  frame_camera(s, View::Auto, 16.0f / 9.0f, &f);
  EXPECT_FALSE(f.cluster);
  EXPECT_EQ(f.objects, f.total);
}

}  // namespace
}  // namespace lx::scene

namespace lx::scene {
namespace {

TEST(Camera, AnObjectIsSeenWholeFromTheFront) {
  Scene s = room(true);
  Camera c = frame_object(s, 4.0f / 3.0f);
  EXPECT_GT(c.position.y, 1536.0f);    // north of it (models face +Y), looking south
  EXPECT_GT(c.position.z, 512.0f);     // and above
  Bounds b = s.bounds();
  for (int k = 0; k < 8; ++k) {
    glm::vec3 p{k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y, k & 4 ? b.max.z : b.min.z};
    EXPECT_TRUE(in_front_and_on_screen(c, p, 4.0f / 3.0f)) << k;
  }
}

}  // namespace
}  // namespace lx::scene
