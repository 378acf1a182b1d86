#include "scene/lighting.h"

#include <gtest/gtest.h>

#include <limits>

namespace lx::scene {

TEST(Attenuation, VanillaIsRadiusOverThreeDistance) {
  EXPECT_NEAR(attenuation(Attenuation::Vanilla, 300, 100), 1.0f, 1e-6f);
  EXPECT_NEAR(attenuation(Attenuation::Vanilla, 300, 300), 1.0f / 3.0f, 1e-6f);
  // The 16-unit minimum radius.
  EXPECT_NEAR(attenuation(Attenuation::Vanilla, 4, 16), attenuation(Attenuation::Vanilla, 16, 16), 1e-7f);
  // Faded tail, zero at 3R, continuous (no step at the start of the fade).
  EXPECT_EQ(attenuation(Attenuation::Vanilla, 300, 900), 0.0f);
  EXPECT_NEAR(attenuation(Attenuation::Vanilla, 300, 674.9f), attenuation(Attenuation::Vanilla, 300, 675.1f), 1e-3f);
  EXPECT_LT(attenuation(Attenuation::Vanilla, 300, 800), 300.0f / 2400.0f);
}

TEST(Attenuation, OpenMWCutsAtOnePointSevenFiveR) {
  EXPECT_NEAR(attenuation(Attenuation::OpenMW, 100, 50), 100.0f / 150.0f, 1e-6f);  // before the fade
  EXPECT_GT(attenuation(Attenuation::OpenMW, 100, 170), 0.0f);
  EXPECT_EQ(attenuation(Attenuation::OpenMW, 100, 175), 0.0f);
  EXPECT_FLOAT_EQ(influence_radius(Attenuation::OpenMW, 100), 175.0f);
}

TEST(Attenuation, PhysicalMatchesVanillaAtAThirdOfR) {
  auto window = [](float d) {
    float q = d / 525.0f;
    return (1 - q * q * q * q) * (1 - q * q * q * q);
  };
  EXPECT_NEAR(attenuation(Attenuation::Physical, 300, 100), 1.0f * window(100), 1e-6f);
  EXPECT_NEAR(attenuation(Attenuation::Physical, 300, 200), 0.25f * window(200), 1e-6f);
  EXPECT_EQ(attenuation(Attenuation::Physical, 300, 525), 0.0f);
}

TEST(Attenuation, InverseSquareHasNoWindow) {
  // (R/3d)^2 all the way: at R, 1/9; far past 1.75R still (R/3d)^2; cut at 64R.
  EXPECT_NEAR(attenuation(Attenuation::InverseSquare, 300, 100), 1.0f, 1e-6f);
  EXPECT_NEAR(attenuation(Attenuation::InverseSquare, 300, 300), 1.0f / 9.0f, 1e-6f);
  EXPECT_NEAR(attenuation(Attenuation::InverseSquare, 300, 3000), 0.01f / 9.0f, 1e-8f);
  EXPECT_FLOAT_EQ(influence_radius(Attenuation::InverseSquare, 300), 64.0f * 300.0f);
  EXPECT_EQ(attenuation(Attenuation::InverseSquare, 300, 64.0f * 300.0f), 0.0f);
  // Physical is the same curve before its window.
  EXPECT_NEAR(attenuation(Attenuation::Physical, 300, 30) / attenuation(Attenuation::InverseSquare, 300, 30), 1.0f, 1e-4f);
}

TEST(Lighting, NegativeLightSubtractsAndResultClamps) {
  Scene s;
  s.environment.ambient = glm::vec3(0.5f);
  s.environment.sun_color = glm::vec3(0.0f);
  PointLight l;
  l.position = {0, 0, 100};
  l.radius = 300;
  l.color = glm::vec3(1.0f);
  s.lights.push_back(l);
  l.flags.negative = true;
  l.color = glm::vec3(0.25f);
  s.lights.push_back(l);
  Material m;
  SurfaceColors c = surface_colors(m, nullptr);
  std::vector<int> all = {0, 1};
  glm::vec3 lit = direct_lighting(s, Attenuation::Vanilla, c, {0, 0, 0}, {0, 0, 1}, all);
  EXPECT_FLOAT_EQ(lit.r, 1.0f);  // 0.5 + 1 - 0.25, clamped
  std::vector<int> neg = {1};
  lit = direct_lighting(s, Attenuation::Vanilla, c, {0, 0, 0}, {0, 0, 1}, neg);
  EXPECT_NEAR(lit.r, 0.25f, 1e-6f);
}

TEST(Lighting, VertexColorsReplaceAmbientAndDiffuse) {
  Material m;
  glm::vec4 vc(0.2f, 0.4f, 0.6f, 0.5f);
  SurfaceColors c = surface_colors(m, &vc);
  EXPECT_FLOAT_EQ(c.diffuse.g, 0.4f);
  EXPECT_FLOAT_EQ(c.alpha, 0.5f);
  m.vertex_colors = VertexColorMode::Emissive;
  c = surface_colors(m, &vc);
  EXPECT_FLOAT_EQ(c.emissive.b, 0.6f);
  EXPECT_FLOAT_EQ(c.diffuse.g, 1.0f);
}

TEST(LightSelection, PerObjectKeepsTouchingLightsRankedByRadiusOverDistanceSquared) {
  Scene s;
  auto add = [&](glm::vec3 p, float r) {
    PointLight l;
    l.position = p;
    l.radius = r;
    s.lights.push_back(l);
  };
  add({0, 0, 0}, 100);     // inside: highest rank (d clamps to 1)
  add({500, 0, 0}, 100);   // 1.75*100 does not reach the box
  add({150, 0, 0}, 200);   // reaches, rank 200/150^2
  add({120, 0, 0}, 50);    // reaches (87.5 from 120 to box edge at 10? no: 110 > 87.5) -> out
  add({60, 0, 0}, 100);    // reaches, rank 100/3600
  Bounds b;
  b.add({-10, -10, -10});
  b.add({10, 10, 10});
  auto chosen = select_lights(s, LightMode::PerObject, Attenuation::OpenMW, b, {}, 8);
  ASSERT_EQ(chosen, (std::vector<int>{0, 4, 2}));
  auto two = select_lights(s, LightMode::PerObject, Attenuation::OpenMW, b, {}, 2);
  EXPECT_EQ(two, (std::vector<int>{0, 4}));
  auto near = select_lights(s, LightMode::NearestCamera, Attenuation::OpenMW, b, {490, 0, 0}, 2);
  EXPECT_EQ(near, (std::vector<int>{1, 2}));
  s.lights[0].flags.off_by_default = true;
  EXPECT_EQ(select_lights(s, LightMode::All, Attenuation::OpenMW, b, {}, 8).size(), 4u);
}

TEST(ToByte, RoundsToTheNearestLevelAndClamps) {
  for (int k = 0; k <= 255; ++k) {
    EXPECT_EQ(to_byte(k / 255.0f), k);
    EXPECT_EQ(to_byte((k - 0.45f) / 255.0f), k) << k;
    EXPECT_EQ(to_byte((k + 0.45f) / 255.0f), k) << k;
  }
  EXPECT_EQ(to_byte(127.5f / 255.0f), 128);  // halves round up
  EXPECT_EQ(to_byte(-0.2f), 0);
  EXPECT_EQ(to_byte(1.7f), 255);
  EXPECT_EQ(to_byte(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(to_byte(-std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(to_byte(std::numeric_limits<float>::quiet_NaN()), 0);
}

}  // namespace lx::scene
