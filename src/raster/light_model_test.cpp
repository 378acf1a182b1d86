// The rasterizer against scene/lighting.h, the C++ light model the ray
// tracer uses: same colours within 2/255 on a flat, top-down-viewed floor.
#include <algorithm>
#include <gtest/gtest.h>

#include "raster/raster_test_util.h"

namespace lx::raster {

namespace {

constexpr int W = 160, H = 90;
const glm::u8vec4 kBase(200, 150, 100, 255);

// A floor larger than the view, one base-coloured texture, lights above.
scene::Scene floor_scene() {
  scene::Scene s;
  int tex = test::add_texture(s, "textures\\base.dds");
  scene::Material m;
  m.ambient = {0.9f, 1.0f, 0.8f};
  m.diffuse = {1.0f, 0.9f, 0.7f};
  m.slot(scene::TextureSlot::Base).texture = tex;
  m.slot(scene::TextureSlot::Base).mipmaps = false;
  test::add_instance(s, test::add_mesh(s, test::quad(400)), test::add_material(s, m));
  s.environment.ambient = glm::vec3(0.1f, 0.08f, 0.12f);
  s.environment.sun_color = glm::vec3(0.0f);
  return s;
}

scene::PointLight light(glm::vec3 p, glm::vec3 c, float r) {
  scene::PointLight l;
  l.position = p;
  l.color = c;
  l.radius = r;
  return l;
}

struct Fixture {
  test::MapDecoder dec;
  Fixture() { dec.rgba["textures\\base.dds"] = test::solid_texture(4, 4, kBase); }
};

// Every 5th pixel against direct_lighting x base; returns the worst error.
int compare_to_cpu(const scene::Scene& s, const Image& img, scene::Attenuation att, const std::vector<int>& lights,
                   std::string* where) {
  scene::SurfaceColors sc = scene::surface_colors(s.materials[0], nullptr);
  glm::vec3 base = glm::vec3(kBase) / 255.0f;
  int worst = 0;
  for (int y = 2; y < H; y += 5)
    for (int x = 2; x < W; x += 5) {
      glm::vec3 p = test::top_down_world(W, H, x, y);
      glm::vec3 lit = scene::direct_lighting(s, att, sc, p, {0, 0, 1}, lights);
      glm::ivec3 want = test::bytes(base * lit);
      int d = test::max_diff(test::rgb(img, x, y), want);
      if (d > worst) {
        worst = d;
        *where = "pixel " + std::to_string(x) + "," + std::to_string(y) + ": got " + test::str(test::rgb(img, x, y)) +
                 ", expected " + test::str(want);
      }
    }
  return worst;
}

std::vector<int> all_lights(const scene::Scene& s) {
  std::vector<int> v;
  for (size_t i = 0; i < s.lights.size(); ++i) v.push_back(int(i));
  return v;
}

}  // namespace

class LightModel : public ::testing::TestWithParam<scene::Attenuation> {};

TEST_P(LightModel, FlatFloorMatchesTheCpuModelWithinTwoLevels) {
  Fixture f;
  scene::Scene s = floor_scene();
  s.environment.sun_color = {0.2f, 0.15f, 0.1f};  // the interior sun, from the side
  s.lights.push_back(light({-30, 10, 40}, {1.0f, 0.6f, 0.3f}, 60));
  s.lights.push_back(light({50, -20, 25}, {0.3f, 0.5f, 1.0f}, 40));
  s.lights.push_back(light({0, 30, 80}, {0.6f, 0.6f, 0.6f}, 120));
  Renderer r(test::context(), s, f.dec.fn());
  RasterOptions o = test::small(W, H);
  o.attenuation = GetParam();
  for (bool cull : {true, false}) {
    o.cull_lights_per_object = cull;
    Image img = r.render(test::top_down(W, H), o);
    std::string where;
    EXPECT_LE(compare_to_cpu(s, img, o.attenuation, all_lights(s), &where), 2) << where << " cull=" << cull;
  }
  EXPECT_TRUE(r.warnings().empty());
}

INSTANTIATE_TEST_SUITE_P(Attenuations, LightModel,
                         ::testing::Values(scene::Attenuation::Vanilla, scene::Attenuation::OpenMW,
                                           scene::Attenuation::Physical, scene::Attenuation::InverseSquare),
                         [](const auto& info) {
                           std::string name(scene::attenuation_name(info.param));
                           std::replace(name.begin(), name.end(), '-', '_');  // gtest names: letters, digits, _
                           return name;
                         });

TEST(LightModel, NegativeLightDarkens) {
  Fixture f;
  scene::Scene s = floor_scene();
  s.lights.push_back(light({0, 0, 30}, {0.8f, 0.8f, 0.8f}, 100));
  RasterOptions o = test::small(W, H);
  Image before;
  {
    Renderer r(test::context(), s, f.dec.fn());
    before = r.render(test::top_down(W, H), o);
  }
  scene::PointLight neg = light({10, 0, 20}, {0.5f, 0.5f, 0.5f}, 40);
  neg.flags.negative = true;
  s.lights.push_back(neg);
  Renderer r(test::context(), s, f.dec.fn());
  Image after = r.render(test::top_down(W, H), o);
  int cx = W / 2 + 10, cy = H / 2;  // under the negative light
  EXPECT_LT(test::rgb(after, cx, cy).r, test::rgb(before, cx, cy).r - 40);
  EXPECT_LT(test::mean_luma(after), test::mean_luma(before));
  std::string where;
  EXPECT_LE(compare_to_cpu(s, after, o.attenuation, all_lights(s), &where), 2) << where;
}

TEST(LightModel, SeventeenLightsAreDarkerWithEightSlotsPerObject) {
  Fixture f;
  scene::Scene s = floor_scene();
  for (int i = 0; i < 17; ++i) {
    float a = float(i) * 6.2831853f / 17.0f;
    s.lights.push_back(light({60 * std::cos(a), 35 * std::sin(a), 30}, {0.25f, 0.22f, 0.2f}, 90));
  }
  Renderer r(test::context(), s, f.dec.fn());
  RasterOptions o = test::small(W, H);
  Image all = r.render(test::top_down(W, H), o);
  o.light_mode = scene::LightMode::PerObject;
  o.max_lights = 8;
  Image per_object = r.render(test::top_down(W, H), o);
  double la = test::mean_luma(all), lp = test::mean_luma(per_object);
  EXPECT_LT(lp, la * 0.85) << "all " << la << ", per-object " << lp;
  // And each is the CPU model with the same light list.
  std::string where;
  EXPECT_LE(compare_to_cpu(s, all, o.attenuation, all_lights(s), &where), 2) << where;
  std::vector<int> eight = scene::select_lights(s, scene::LightMode::PerObject, o.attenuation,
                                                s.meshes[0].bounds, {0, 0, 500}, 8);
  ASSERT_EQ(eight.size(), 8u);
  EXPECT_LE(compare_to_cpu(s, per_object, o.attenuation, eight, &where), 2) << where;
}

TEST(LightModel, NearestCameraUsesTheLightsNearestTheEye) {
  Fixture f;
  scene::Scene s = floor_scene();
  s.lights.push_back(light({-50, 0, 300}, {1, 0, 0}, 200));  // high up: the nearest to the eye
  s.lights.push_back(light({50, 0, 20}, {0, 1, 0}, 60));
  s.lights.push_back(light({0, 30, 10}, {0, 0, 1}, 60));
  Renderer r(test::context(), s, f.dec.fn());
  RasterOptions o = test::small(W, H);
  o.light_mode = scene::LightMode::NearestCamera;
  o.max_lights = 1;
  scene::Camera cam = test::top_down(W, H);
  Image img = r.render(cam, o);
  std::vector<int> pick = scene::select_lights(s, o.light_mode, o.attenuation, {}, cam.position, 1);
  ASSERT_EQ(pick, std::vector<int>{0});
  std::string where;
  EXPECT_LE(compare_to_cpu(s, img, o.attenuation, pick, &where), 2) << where;
}

TEST(LightModel, LightsOffByDefaultDoNotLight) {
  Fixture f;
  scene::Scene s = floor_scene();
  s.lights.push_back(light({0, 0, 30}, {1, 1, 1}, 100));
  s.lights.back().flags.off_by_default = true;
  Renderer r(test::context(), s, f.dec.fn());
  Image img = r.render(test::top_down(W, H), test::small(W, H));
  std::string where;
  EXPECT_LE(compare_to_cpu(s, img, scene::Attenuation::Vanilla, {}, &where), 2) << where;
}

TEST(LightModel, FogBlendsTowardsTheFogColourByDistance) {
  Fixture f;
  scene::Scene s = floor_scene();
  s.lights.push_back(light({0, 0, 30}, {1, 1, 1}, 100));
  s.environment.fog = true;
  s.environment.fog_color = {0.3f, 0.5f, 0.9f};
  s.environment.fog_start = 100;
  s.environment.fog_end = 300;
  Renderer r(test::context(), s, f.dec.fn());
  RasterOptions o = test::small(W, H);
  scene::SurfaceColors sc = scene::surface_colors(s.materials[0], nullptr);
  for (float height : {50.0f, 200.0f, 260.0f, 400.0f}) {
    Image img = r.render(test::top_down(W, H, height), o);
    // Orthographic: every fragment lies `height` along its ray.
    for (auto [x, y] : {std::pair{W / 2, H / 2}, std::pair{10, 10}}) {
      glm::vec3 p = test::top_down_world(W, H, x, y);
      glm::vec3 lit = scene::direct_lighting(s, o.attenuation, sc, p, {0, 0, 1}, all_lights(s));
      glm::vec3 surface = glm::vec3(kBase) / 255.0f * lit;
      glm::vec3 want = glm::mix(s.environment.fog_color, surface, scene::fog_factor(s.environment, height));
      EXPECT_LE(test::max_diff(test::rgb(img, x, y), test::bytes(want)), 2) << "height " << height;
    }
  }
  o.fog = false;  // the option turns it off
  Image clear = r.render(test::top_down(W, H, 400.0f), o);
  EXPECT_NE(test::rgb(clear, W / 2, H / 2), test::bytes(s.environment.fog_color));
}

TEST(LightModel, VertexColoursFollowTheMaterialsMode) {
  scene::Scene s;
  scene::Mesh q = test::quad(400);
  q.colors.assign(4, glm::vec4(0.2f, 0.6f, 1.0f, 1.0f));
  int mesh = test::add_mesh(s, q);
  scene::Material m;
  m.vertex_colors = scene::VertexColorMode::AmbientDiffuse;
  test::add_instance(s, mesh, test::add_material(s, m));
  s.environment.ambient = glm::vec3(0.5f);
  s.environment.sun_color = glm::vec3(0.0f);
  Renderer r(test::context(), s, nullptr);
  Image img = r.render(test::top_down(W, H), test::small(W, H));
  EXPECT_LE(test::max_diff(test::rgb(img, 5, 5), test::bytes({0.1f, 0.3f, 0.5f})), 1);

  s.materials[0].vertex_colors = scene::VertexColorMode::Emissive;
  Renderer r2(test::context(), s, nullptr);
  img = r2.render(test::top_down(W, H), test::small(W, H));
  EXPECT_LE(test::max_diff(test::rgb(img, 5, 5), test::bytes({0.7f, 1.0f, 1.0f})), 1);  // E + A*ambient, clamped

  s.materials[0].vertex_colors = scene::VertexColorMode::Ignore;
  Renderer r3(test::context(), s, nullptr);
  img = r3.render(test::top_down(W, H), test::small(W, H));
  EXPECT_LE(test::max_diff(test::rgb(img, 5, 5), test::bytes({0.5f, 0.5f, 0.5f})), 1);
}

TEST(LightModel, CullingAndTheLightGridChangeNothingButTheCost) {
  Fixture f;
  scene::Scene s = floor_scene();
  for (int i = 0; i < 24; ++i)  // small lights all over the floor
    s.lights.push_back(light({float(i % 6) * 28 - 70, float(i / 6) * 22 - 33, 12}, {0.3f, 0.25f, 0.2f}, 12));
  Renderer r(test::context(), s, f.dec.fn());
  RasterOptions o = test::small(W, H);
  o.grid_cell = 64;  // the 800-unit floor in 8 x 8 cells
  Image grid = r.render(test::top_down(W, H), o);
  EXPECT_EQ(r.stats().grid_draws, 1u);
  size_t grid_passes = r.stats().light_loop_passes;
  o.light_grid = false;
  Image listed = r.render(test::top_down(W, H), o);
  EXPECT_EQ(r.stats().grid_draws, 0u);
  EXPECT_EQ(r.stats().light_loop_passes, 24u);
  o.cull_lights_per_object = false;
  Image looped = r.render(test::top_down(W, H), o);
  EXPECT_LT(grid_passes, 8u);  // a cell sees a few of the 24
  int worst = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      worst = std::max(worst, test::max_diff(test::rgb(grid, x, y), test::rgb(looped, x, y)));
      worst = std::max(worst, test::max_diff(test::rgb(listed, x, y), test::rgb(looped, x, y)));
    }
  EXPECT_LE(worst, 1);
  std::string where;
  EXPECT_LE(compare_to_cpu(s, grid, o.attenuation, all_lights(s), &where), 2) << where;
}

TEST(LightModel, LightsAndInstancesAreReadAgainEachFrame) {
  Fixture f;
  scene::Scene s = floor_scene();
  s.lights.push_back(light({-40, 0, 20}, {1, 1, 1}, 50));
  Renderer r(test::context(), s, f.dec.fn());
  RasterOptions o = test::small(W, H);
  Image before = r.render(test::top_down(W, H), o);
  s.lights[0].position.x = 40;
  scene::Material red = test::unlit({1, 0, 0});
  test::add_instance(s, test::add_mesh(s, test::quad(5, 10)), test::add_material(s, red));  // appended
  Image after = r.render(test::top_down(W, H), o);
  EXPECT_GT(test::rgb(before, W / 2 - 40, H / 2 + 20).r, test::rgb(after, W / 2 - 40, H / 2 + 20).r + 50);
  EXPECT_LT(test::rgb(before, W / 2 + 40, H / 2 + 20).r + 50, test::rgb(after, W / 2 + 40, H / 2 + 20).r);
  EXPECT_EQ(test::rgb(after, W / 2, H / 2), glm::ivec3(255, 0, 0));
}

}  // namespace lx::raster
