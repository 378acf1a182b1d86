// Debug balls and glow: both drawn in the fragment shader from the eye ray's
// distance to each light, without any added geometry.
#include <gtest/gtest.h>

#include "raster/camera.h"
#include "raster/raster_test_util.h"

namespace lx::raster {

namespace {

constexpr int W = 160, H = 90;

scene::Scene lit_floor() {
  scene::Scene s;
  scene::Material m;
  m.diffuse = glm::vec3(0.5f);
  m.ambient = glm::vec3(0.5f);
  test::add_instance(s, test::add_mesh(s, test::quad(400)), test::add_material(s, m));
  s.environment.ambient = glm::vec3(0.2f);
  s.environment.sun_color = glm::vec3(0.0f);
  return s;
}

scene::PointLight light(glm::vec3 p, glm::vec3 c, float r = 60) {
  scene::PointLight l;
  l.position = p;
  l.color = c;
  l.radius = r;
  return l;
}

}  // namespace

TEST(LightDebug, TheLightsPixelTakesItsColourInPerspective) {
  scene::Scene s = lit_floor();
  s.lights.push_back(light({10, 20, 40}, {0.2f, 1.0f, 0.4f}));
  scene::Camera cam;
  cam.position = {-150, -200, 180};
  cam.target = {0, 0, 0};
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W * 2, H * 2);
  auto at = project_to_pixel(cam, o.width, o.height, s.lights[0].position);
  ASSERT_TRUE(at);
  int x = int(at->x), y = int(at->y);
  Image plain = r.render(cam, o);
  o.debug_lights = true;
  Image debug = r.render(cam, o);
  EXPECT_LE(test::max_diff(test::rgb(debug, x, y), test::bytes(s.lights[0].color)), 1)
      << test::str(test::rgb(debug, x, y));
  EXPECT_GT(test::max_diff(test::rgb(plain, x, y), test::bytes(s.lights[0].color)), 20);
  // Far from the light the frame is unchanged.
  EXPECT_EQ(test::rgb(debug, 2, 2), test::rgb(plain, 2, 2));
}

TEST(LightDebug, BallIsRingedByTheInvertedSurfaceAndHiddenBehindIt) {
  scene::Scene s = lit_floor();
  s.lights.push_back(light({0, 0, 40}, {1.0f, 0.2f, 0.2f}));
  s.lights.push_back(light({-50, 0, -30}, {0.2f, 0.2f, 1.0f}));  // under the floor
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  o.debug_radius = 12;
  Image plain = r.render(test::top_down(W, H), o);
  o.debug_lights = true;
  Image img = r.render(test::top_down(W, H), o);
  int cx = W / 2, cy = H / 2;  // one world unit a pixel: the ball's centre pixel is (80, 45)
  EXPECT_EQ(test::rgb(img, cx, cy), test::bytes(s.lights[0].color));
  EXPECT_EQ(test::rgb(img, cx + 6, cy), test::bytes(s.lights[0].color));          // 0.54 R
  glm::ivec3 surface = test::rgb(plain, cx + 10, cy);                              // 0.88 R: the ring
  EXPECT_LE(test::max_diff(test::rgb(img, cx + 10, cy), glm::ivec3(255) - surface), 1);
  EXPECT_EQ(test::rgb(img, cx + 14, cy), test::rgb(plain, cx + 14, cy));          // outside
  EXPECT_EQ(test::rgb(img, cx - 50, cy), test::rgb(plain, cx - 50, cy));          // the light under the floor
}

TEST(LightDebug, LightsTheSlotLimitDroppedAreHatched) {
  scene::Scene s = lit_floor();
  s.lights.push_back(light({-40, 0, 20}, {1.0f, 1.0f, 0.0f}, 100));  // ranked first: larger and nearer
  s.lights.push_back(light({40, 0, 30}, {0.0f, 1.0f, 1.0f}, 50));
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  o.debug_lights = true;
  o.light_mode = scene::LightMode::PerObject;
  o.max_lights = 1;
  Image img = r.render(test::top_down(W, H), o);
  auto share_of_colour = [&](int cx, glm::vec3 c) {
    int hits = 0, total = 0;
    for (int dy = -5; dy <= 5; ++dy)
      for (int dx = -5; dx <= 5; ++dx, ++total) hits += test::rgb(img, cx + dx, H / 2 + dy) == test::bytes(c);
    return double(hits) / total;
  };
  EXPECT_EQ(share_of_colour(W / 2 - 40, s.lights[0].color), 1.0);
  double hatched = share_of_colour(W / 2 + 40, s.lights[1].color);
  EXPECT_GT(hatched, 0.3);
  EXPECT_LT(hatched, 0.7);
  o.max_lights = 2;  // nothing dropped: both solid
  img = r.render(test::top_down(W, H), o);
  EXPECT_EQ(share_of_colour(W / 2 + 40, s.lights[1].color), 1.0);
}

TEST(LightDebug, GlowAddsAHaloOnlyWhereTheSurfaceIsBehindTheLight) {
  scene::Scene s;
  test::add_instance(s, test::add_mesh(s, test::quad(400)), test::add_material(s, test::unlit(glm::vec3(0.1f))));
  s.lights.push_back(light({0, 0, 40}, {1.0f, 0.5f, 0.25f}));
  s.lights.push_back(light({-50, 0, -30}, {1.0f, 1.0f, 1.0f}));  // under the floor: no halo
  s.lights.back().glow_radius = 10.0f;                            // and its own radius
  s.lights.push_back(light({50, 0, 30}, {0.0f, 1.0f, 0.0f}));
  s.lights.back().glow_strength = 0.0f;  // switched off for this light
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  o.glow = true;
  o.glow_radius = 20;
  o.glow_strength = 0.5f;
  Image img = r.render(test::top_down(W, H), o);
  int cx = W / 2, cy = H / 2;
  // 0.1 + 0.5 * colour * (1 - d^2/R^2)^6
  EXPECT_LE(test::max_diff(test::rgb(img, cx, cy), test::bytes(glm::vec3(0.1f) + 0.5f * glm::vec3(1, 0.5f, 0.25f))), 1);
  // Pixel (cx + 10) is centred 10.5 units off the light.
  float k10 = std::pow(1.0f - 10.5f * 10.5f / 400.0f, 6.0f);
  EXPECT_LE(test::max_diff(test::rgb(img, cx + 10, cy), test::bytes(glm::vec3(0.1f) + 0.5f * k10 * glm::vec3(1, 0.5f, 0.25f))), 1);
  EXPECT_EQ(test::rgb(img, cx + 25, cy), test::bytes(glm::vec3(0.1f)));
  EXPECT_EQ(test::rgb(img, cx - 50, cy), test::bytes(glm::vec3(0.1f)));
  EXPECT_EQ(test::rgb(img, cx + 50, cy), test::bytes(glm::vec3(0.1f)));
}

}  // namespace lx::raster
