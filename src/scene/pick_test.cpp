#include "scene/pick.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace lx::scene {

namespace {

// An axis-aligned box of half size 1 about the origin, faces outward (counter-clockwise seen from outside).
Mesh unit_box() {
  Mesh m;
  m.name = "box";
  for (int i = 0; i < 8; ++i) m.positions.push_back({(i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1});
  // Each face as a quad a, b, c, d counter-clockwise from outside.
  const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : faces) m.indices.insert(m.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
  m.compute_bounds();
  return m;
}

Scene boxes(const std::vector<glm::mat4>& transforms) {
  Scene s;
  s.meshes.push_back(unit_box());
  s.materials.push_back(Material{});
  for (const glm::mat4& t : transforms) {
    Instance inst;
    inst.mesh = 0, inst.material = 0, inst.transform = t;
    s.instances.push_back(inst);
  }
  return s;
}

glm::mat4 at(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }

Ray ray(glm::vec3 o, glm::vec3 d) {
  Ray r;
  r.origin = o, r.direction = glm::normalize(d);
  return r;
}

}  // namespace

TEST(Pick, TheNearerOfTwoBoxesWinsWhateverTheirOrder) {
  for (bool far_first : {true, false}) {
    Scene s = far_first ? boxes({at({0, 20, 0}), at({0, 10, 0})}) : boxes({at({0, 10, 0}), at({0, 20, 0})});
    auto h = pick(s, ray({0, 0, 0}, {0, 1, 0}));
    ASSERT_TRUE(h);
    EXPECT_EQ(h->instance, far_first ? 1 : 0);
    EXPECT_NEAR(h->distance, 9.0f, 1e-4f);  // the near box's face at y = 9
    EXPECT_NEAR(h->point.y, 9.0f, 1e-4f);
    EXPECT_NEAR(glm::distance(h->normal, glm::vec3(0, -1, 0)), 0.0f, 1e-5f);
  }
}

TEST(Pick, MissesBesideBehindAndBeyondTheRange) {
  Scene s = boxes({at({0, 10, 0})});
  EXPECT_FALSE(pick(s, ray({0, 0, 0}, {1, 0, 0})));      // beside
  EXPECT_FALSE(pick(s, ray({0, 0, 0}, {0, -1, 0})));     // behind
  EXPECT_FALSE(pick(s, ray({1.5f, 0, 0}, {0, 1, 0})));   // passes its side
  Ray r = ray({0, 0, 0}, {0, 1, 0});
  r.t_max = 8.5f;  // the far plane before the box
  EXPECT_FALSE(pick(s, r));
  r.t_max = 1e9f, r.t_min = 9.5f;  // the near plane past its front: the inside of its back face is culled
  EXPECT_FALSE(pick(s, r));
  EXPECT_FALSE(pick(Scene{}, ray({0, 0, 0}, {0, 1, 0})));
}

TEST(Pick, RotatedAndScaledInstanceIsHitWhereItIsInTheWorld) {
  // Scaled to 4 x 1 x 1 (half sizes), turned 90 degrees about Z (so long along Y), moved to x = 10.
  glm::mat4 t = at({10, 0, 0}) * glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1}) *
                glm::scale(glm::mat4(1.0f), {4, 1, 1});
  Scene s = boxes({t});
  // From the -X side at y = 3: inside the long side, which faces -X at x = 9.
  auto h = pick(s, ray({0, 3, 0}, {1, 0, 0}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->instance, 0);
  EXPECT_NEAR(h->distance, 9.0f, 1e-4f);
  EXPECT_NEAR(glm::distance(h->normal, glm::vec3(-1, 0, 0)), 0.0f, 1e-5f);
  // Along -Y from far away: the end face at y = 4, with the distance in world units.
  h = pick(s, ray({10, 100, 0.5f}, {0, -1, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->distance, 96.0f, 1e-3f);
  EXPECT_NEAR(h->point.y, 4.0f, 1e-4f);
  EXPECT_NEAR(glm::distance(h->normal, glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
  // Where the unturned box would be (x 6..14 at y = 0.. 1) but the turned one is not.
  EXPECT_FALSE(pick(s, ray({13, -20, 0}, {0, 1, 0})));
  // A slanted ray, checked against the plane it must land on.
  h = pick(s, ray({0, 0, 3}, {1, 0.2f, -0.4f}));  // at x = 9: y 1.8, z -0.6
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->point.x, 9.0f, 1e-3f);
}

TEST(Pick, BackFacesCountOnlyWhereTheRasterizerDrawsThem) {
  // A one-sided quad at y = 10 facing -Y (towards the origin).
  Scene s;
  Mesh q;
  q.positions = {{-1, 10, -1}, {1, 10, -1}, {1, 10, 1}, {-1, 10, 1}};
  q.indices = {0, 1, 2, 0, 2, 3};  // counter-clockwise seen from -Y
  q.compute_bounds();
  s.meshes.push_back(q);
  s.materials.push_back(Material{});
  Instance inst;
  inst.mesh = 0, inst.material = 0;
  s.instances.push_back(inst);
  EXPECT_TRUE(pick(s, ray({0, 0, 0}, {0, 1, 0})));
  EXPECT_FALSE(pick(s, ray({0, 20, 0}, {0, -1, 0})));  // its back
  s.materials[0].two_sided = true;
  EXPECT_TRUE(pick(s, ray({0, 20, 0}, {0, -1, 0})));
  // The winding the rasterizer culls by is the world triangle's: a half turn about Z moves the quad to
  // y = -10 facing +Y; a mirror in Y moves it there too but facing -Y (the mirror turns the winding over).
  s.materials[0].two_sided = false;
  s.instances[0].transform = glm::scale(glm::mat4(1.0f), {-1, -1, 1});  // det > 0
  auto h = pick(s, ray({0, 0, 0}, {0, -1, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(glm::distance(h->normal, glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
  EXPECT_FALSE(pick(s, ray({0, -20, 0}, {0, 1, 0})));
  s.instances[0].transform = glm::scale(glm::mat4(1.0f), {1, -1, 1});  // det < 0
  EXPECT_FALSE(pick(s, ray({0, 0, 0}, {0, -1, 0})));
  h = pick(s, ray({0, -20, 0}, {0, 1, 0}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->distance, 10.0f, 1e-4f);
  EXPECT_NEAR(glm::distance(h->normal, glm::vec3(0, -1, 0)), 0.0f, 1e-5f);
}

TEST(Pick, OverlaysAndAdditiveSpritesAreLookedThrough) {
  Scene s = boxes({at({0, 10, 0}), at({0, 10, 0}), at({0, 5, 0})});
  s.instances[1].overlay_of = 0;  // a terrain layer on the first
  Material glow;
  glow.alpha_mode = AlphaMode::Blend;
  glow.src_blend = BlendFactor::SrcAlpha, glow.dst_blend = BlendFactor::One;
  s.materials.push_back(glow);
  s.instances[2].material = 1;  // a flame in front
  auto h = pick(s, ray({0, 0, 0}, {0, 1, 0}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->instance, 0);
  s.materials[1].dst_blend = BlendFactor::InvSrcAlpha;  // ordinary alpha blending hides what is behind
  h = pick(s, ray({0, 0, 0}, {0, 1, 0}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->instance, 2);
}

TEST(PixelRay, TheImageCentreLooksAtTheTargetAndTheCornersSpanTheFieldOfView) {
  Camera c;
  c.position = {100, -300, 250};
  c.target = {-20, 40, 10};
  c.fov_degrees = 50;
  c.near_plane = 2, c.far_plane = 5000;
  Ray r = pixel_ray(c, 640, 360, 320, 180);
  glm::vec3 want = glm::normalize(c.target - c.position);
  EXPECT_NEAR(glm::distance(r.direction, want), 0.0f, 1e-5f);
  EXPECT_EQ(r.origin, c.position);
  EXPECT_NEAR(r.t_min, 2.0f, 1e-4f);
  EXPECT_NEAR(r.t_max, 5000.0f, 1e-1f);
  // The top edge's middle is half the vertical field of view above the centre, the right edge's the horizontal.
  Ray top = pixel_ray(c, 640, 360, 320, 0);
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(top.direction, want))), 25.0f, 1e-3f);
  EXPECT_GT(top.direction.z, want.z);  // up is +Z
  Ray right = pixel_ray(c, 640, 360, 640, 180);
  float half_h = glm::degrees(std::atan(std::tan(glm::radians(25.0f)) * 640.0f / 360.0f));
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(right.direction, want))), half_h, 1e-3f);
  // Orthographic: parallel rays from the plane through the eye, the centre's from the eye itself.
  c.orthographic = true;
  c.ortho_height = 200;
  r = pixel_ray(c, 640, 360, 320, 180);
  EXPECT_NEAR(glm::distance(r.origin, c.position), 0.0f, 1e-3f);
  EXPECT_NEAR(glm::distance(r.direction, want), 0.0f, 1e-5f);
  Ray corner = pixel_ray(c, 640, 360, 0, 0);
  EXPECT_NEAR(glm::distance(corner.direction, want), 0.0f, 1e-6f);
  glm::vec3 off = corner.origin - c.position;
  EXPECT_NEAR(std::abs(glm::dot(off, want)), 0.0f, 1e-3f);
  EXPECT_NEAR(glm::length(off), std::hypot(100.0f, 100.0f * 640.0f / 360.0f), 1e-2f);
}

TEST(PixelRay, AClickOnABoxInTheMiddleOfTheViewPicksIt) {
  Scene s = boxes({at({0, 0, 0}), at({0, 40, 0})});
  Camera c;
  c.position = {0, -50, 0};
  c.target = {0, 0, 0};
  auto h = pick(s, pixel_ray(c, 320, 200, 160, 100));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->instance, 0);
  EXPECT_NEAR(h->distance, 49.0f, 1e-3f);
  EXPECT_FALSE(pick(s, pixel_ray(c, 320, 200, 2, 2)));  // a corner sees past both
}

}  // namespace lx::scene
