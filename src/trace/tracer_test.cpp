#include "trace/trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/error.h"
#include "trace/test_scenes.h"

namespace lx::trace {
namespace {

using namespace testing;

// A floor whose vertex colours are a linear function of position (which
// barycentric interpolation reproduces), lit by a mix of lights.
scene::Scene lit_floor() {
  scene::Scene s;
  scene::Mesh m = quad({-2000, -2000, 0}, {4000, 0, 0}, {0, 4000, 0}, "floor");
  for (const glm::vec3& p : m.positions) m.colors.push_back({0.5f + p.x / 8000, 0.5f + p.y / 8000, 0.6f, 1.0f});
  int floor = add_mesh(s, m);
  place(s, floor, add_material(s, scene::Material{}));
  s.environment.ambient = glm::vec3(0.1f, 0.12f, 0.15f);
  s.environment.sun_color = glm::vec3(0.2f);
  s.environment.fog = true;
  s.environment.fog_color = {0.3f, 0.3f, 0.4f};
  s.environment.fog_start = 300;
  s.environment.fog_end = 4000;
  s.lights.push_back(light({0, 0, 300}, {1.0f, 0.8f, 0.6f}, 600, 4));
  scene::PointLight neg = light({500, 300, 100}, glm::vec3(0.3f), 300, 4);
  neg.flags.negative = true;
  s.lights.push_back(neg);
  scene::PointLight off = light({-300, 0, 100}, glm::vec3(1.0f), 600, 4);
  off.flags.off_by_default = true;
  s.lights.push_back(off);
  s.lights.push_back(light({100000, 0, 100}, glm::vec3(1.0f), 100, 4));  // reaches nothing
  s.camera.position = {0, -1500, 800};
  s.camera.target = {0, 0, 0};
  return s;
}

// The bytes are scene::to_byte of the float image, pixel by pixel (the
// tracer converts four channels at once): with values past 1 (no clamp), a
// mean of several samples, and alpha 255.
TEST(Tracer, BytesAreToByteOfTheFloats) {
  // A floor lit past 1 under a bright light, dark far from it.
  scene::Scene s;
  int floor = add_mesh(s, quad({-4000, -4000, 0}, {8000, 0, 0}, {0, 8000, 0}, "floor"));
  scene::Material m;
  m.ambient = glm::vec3(0.0f);
  place(s, floor, add_material(s, m));
  s.environment.ambient = glm::vec3(0.0f);
  s.environment.sun_color = glm::vec3(0.0f);
  s.lights.push_back(light({0, 0, 100}, glm::vec3(1.0f), 1200, 4));
  s.camera.position = {0, -1500, 800};
  s.camera.target = {0, 0, 0};
  Tracer t(s, {});
  for (int spp : {1, 3}) {
    TraceOptions o = small();
    o.shadows = Shadows::None;
    o.attenuation = scene::Attenuation::InverseSquare;
    o.clamp_lighting = false;
    o.spp = spp;
    TraceResult r = t.render(s.camera, o);
    ASSERT_EQ(r.rgba8.size(), r.color.rgba.size());
    int over = 0, under = 0;
    for (size_t i = 0; i < r.rgba8.size(); ++i) {
      const float f = r.color.rgba[i];
      ASSERT_EQ(r.rgba8[i], i % 4 == 3 ? 255 : scene::to_byte(f)) << "byte " << i << " from " << f;
      over += i % 4 != 3 && f > 1.0f;
      under += i % 4 != 3 && f < 1.0f / 255;
    }
    EXPECT_GT(over, 0);   // the range's ends were met
    EXPECT_GT(under, 0);
  }
}

TEST(Tracer, ShadowsNoneIsTheSharedLightModel) {
  scene::Scene s = lit_floor();
  Tracer t(s, {});
  std::vector<int> all = {0, 1, 2, 3};
  for (scene::Attenuation att : {scene::Attenuation::Vanilla, scene::Attenuation::OpenMW}) {
    TraceOptions o = small();
    o.shadows = Shadows::None;
    o.attenuation = att;
    TraceResult r = t.render(s.camera, o);
    int exact = 0, n = 0, floor_pixels = 0;
    for (int y = 0; y < o.height; ++y)
      for (int x = 0; x < o.width; ++x) {
        Tracer::Ray ray = Tracer::camera_ray(s.camera, o.width, o.height, x + 0.5f, y + 0.5f);
        float th = -ray.origin.z / ray.dir.z;
        glm::vec3 p = ray.origin + th * ray.dir;
        glm::vec3 want = s.environment.fog_color;
        if (ray.dir.z < 0 && th >= ray.tnear && th <= ray.tfar && std::abs(p.x) < 2000 && std::abs(p.y) < 2000) {
          ++floor_pixels;
          glm::vec4 vc(0.5f + p.x / 8000, 0.5f + p.y / 8000, 0.6f, 1.0f);
          scene::SurfaceColors c = scene::surface_colors(s.materials[0], &vc);
          glm::vec3 lit = scene::direct_lighting(s, att, c, p, {0, 0, 1}, all);
          want = glm::mix(s.environment.fog_color, lit, scene::fog_factor(s.environment, glm::distance(p, s.camera.position)));
        }
        glm::ivec3 got = px(r, x, y);
        for (int k = 0; k < 3; ++k) {
          int w = scene::to_byte(want[k]);
          EXPECT_LE(std::abs(got[k] - w), 1) << x << "," << y << " channel " << k;
          exact += got[k] == w;
          ++n;
        }
      }
    EXPECT_GT(floor_pixels, o.width * o.height / 2);
    EXPECT_GE(exact, n * 95 / 100);
  }
}

// Without the clamp the float image is base x lit past 1: a light of
// colour 1 close above a floor of diffuse 0.25 lights it 4x past what the
// clamped image can show, and the clamped image is the clamp of it.
TEST(Tracer, NoClampKeepsTheLightingLinear) {
  scene::Scene s;
  int floor = add_mesh(s, quad({-2000, -2000, 0}, {4000, 0, 0}, {0, 4000, 0}, "floor"));
  scene::Material m;
  m.diffuse = glm::vec3(0.25f);
  m.ambient = glm::vec3(0.0f);
  place(s, floor, add_material(s, m));
  s.environment.ambient = glm::vec3(0.0f);
  s.environment.sun_color = glm::vec3(0.0f);
  s.lights.push_back(light({0, 0, 100}, glm::vec3(1.0f), 1200, 4));  // R/3d = 4 under the light
  s.camera.position = {0, -1500, 800};
  s.camera.target = {0, 0, 0};
  Tracer t(s, {});
  TraceOptions o = small();
  o.shadows = Shadows::None;
  o.attenuation = scene::Attenuation::InverseSquare;
  TraceResult clamped = t.render(s.camera, o);
  o.clamp_lighting = false;
  TraceResult linear = t.render(s.camera, o);
  float brightest = 0.0f;
  for (size_t i = 0; i < linear.color.rgba.size(); ++i) {
    float l = linear.color.rgba[i], c = clamped.color.rgba[i];
    if (i % 4 == 3) continue;  // alpha
    brightest = std::max(brightest, l);
    EXPECT_NEAR(c, std::min(l, 1.0f), 1e-5f) << i;
  }
  EXPECT_GT(brightest, 2.0f);  // D x (R/3d)^2 reaches 0.25 x 16 right under the light
}

TEST(Tracer, UnoccludedSoftAndHardShadowsEqualTheUnshadowedImage) {
  // Small lights, nothing in the way: every visibility estimator gives the
  // centre term back (area mode to within its small-light approximation).
  scene::Scene s = lit_floor();
  Tracer t(s, {});
  TraceOptions o = small();
  o.shadows = Shadows::None;
  TraceResult ref = t.render(s.camera, o);
  for (auto [sh, mode] : {std::pair(Shadows::Hard, AreaMode::Area), std::pair(Shadows::Soft, AreaMode::SoftShadow),
                          std::pair(Shadows::Soft, AreaMode::Area)}) {
    o.shadows = sh;
    o.area_mode = mode;
    TraceResult r = t.render(s.camera, o);
    int max_diff = 0;
    for (size_t i = 0; i < r.rgba8.size(); ++i) max_diff = std::max(max_diff, std::abs(r.rgba8[i] - ref.rgba8[i]));
    EXPECT_LE(max_diff, 1) << shadows_name(sh) << " " << area_mode_name(mode);
    EXPECT_GT(r.stats.shadow_rays, 0u);
  }
}

TEST(Tracer, SameImageWhateverTheThreadsAndProgressiveOrNot) {
  scene::Scene s = penumbra_scene(8);
  Tracer t(s, {});
  TraceOptions o = small();
  o.spp = 4;
  o.tile_size = 8;
  o.threads = 1;
  TraceResult one = t.render(s.camera, o);
  o.threads = 2;
  TraceResult two = t.render(s.camera, o);
  EXPECT_EQ(one.rgba8, two.rgba8);
  EXPECT_EQ(one.color.rgba, two.color.rgba);
  EXPECT_EQ(one.stats.rays(), two.stats.rays());

  o.progressive_every = 2;
  std::vector<int> passes;
  int progress_calls = 0;
  TraceResult prog = t.render(
      s.camera, o,
      [&](const TraceProgress& p) {
        ++progress_calls;
        EXPECT_LE(p.tiles_done, p.tiles_total);
        return true;
      },
      [&](const TraceResult& partial, int n) {
        passes.push_back(n);
        EXPECT_EQ(partial.rgba8.size(), one.rgba8.size());
      });
  EXPECT_EQ(prog.color.rgba, one.color.rgba);
  EXPECT_EQ(passes, (std::vector<int>{2, 4}));
  EXPECT_EQ(progress_calls, 4 * 8 * 5);  // 4 passes of 8 x 5 tiles
  // Another seed, another image.
  o.seed = 99;
  o.progressive_every = 0;
  EXPECT_NE(t.render(s.camera, o).color.rgba, one.color.rgba);
}

// Pixels across the row whose value is strictly between 5% and 95% of the
// fully lit value.
int penumbra_pixels(const TraceResult& r) {
  int y = r.color.height / 2, n = 0;
  float lit = red(r, r.color.width - 1, y);
  EXPECT_GT(lit, 0.1f);
  EXPECT_LT(red(r, 0, y), 0.05f * lit);  // the umbra
  for (int x = 0; x < r.color.width; ++x) {
    float v = red(r, x, y);
    n += v > 0.05f * lit && v < 0.95f * lit;
  }
  return n;
}

TEST(Tracer, PenumbraWidensAsTheLightGrows) {
  // 2 world units per pixel; the penumbra is 2r wide: r pixels.
  scene::Scene s = penumbra_scene(8);
  Tracer t(s, {});
  TraceOptions o = small();
  o.light_samples = 32;
  std::vector<int> widths;
  for (float r : {2.0f, 8.0f, 24.0f}) {
    o.light_size = r;
    widths.push_back(penumbra_pixels(t.render(s.camera, o)));
    EXPECT_NEAR(widths.back(), r, 0.3 * r + 1.5) << r;
  }
  EXPECT_LT(widths[0], widths[1]);
  EXPECT_LT(widths[1], widths[2]);
  // Without the option, the scene's emitter radius (8) is used.
  o.light_size.reset();
  EXPECT_EQ(penumbra_pixels(t.render(s.camera, o)), widths[1]);
  o.shadows = Shadows::Hard;
  EXPECT_LE(penumbra_pixels(t.render(s.camera, o)), 1);
}

TEST(Tracer, AlphaTestedOccluderCastsACutOutShadow) {
  // A plate over [-100, 100]^2 at z = 200 whose texture is clear for u < 0.5
  // (x < 0); the light at (0, 0, 400) projects plate x onto floor 2x.
  for (bool alpha_test : {true, false}) {
    scene::Scene s = penumbra_scene(1, 512);
    s.instances.pop_back();  // the half-plane plate
    MemoryTextures tex;
    std::vector<uint8_t> rgba;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) rgba.insert(rgba.end(), {255, 0, 0, static_cast<uint8_t>(x < 2 ? 0 : 255)});
    scene::Material m;
    m.slot(scene::TextureSlot::Base).texture = tex.add(s, "textures\\leaf.dds", 4, 4, rgba);
    m.alpha_mode = alpha_test ? scene::AlphaMode::Test : scene::AlphaMode::Opaque;
    int plate = add_mesh(s, quad({-100, -100, 200}, {200, 0, 0}, {0, 200, 0}, "leaf"));
    place(s, plate, add_material(s, m));
    Tracer t(s, tex.decoder());
    EXPECT_TRUE(t.warnings().empty());
    TraceOptions o = small();
    o.shadows = Shadows::Hard;
    TraceResult r = t.render(s.camera, o);  // near plane below the plate: the floor only
    auto at = [&](float wx) { return red(r, static_cast<int>((wx + 256) / 8), 18); };
    EXPECT_GT(at(-300), 0.3f);
    EXPECT_GT(at(300), 0.3f);
    EXPECT_LT(at(100), 0.01f);  // under the opaque half
    if (alpha_test) {
      EXPECT_GT(at(-100), 0.3f) << "light passes the clear texels";
    } else {
      EXPECT_LT(at(-100), 0.01f);
    }

    // Seen from above, the camera looks through the clear half too.
    scene::Camera cam = s.camera;
    cam.near_plane = 1;
    o.shadows = Shadows::None;
    TraceResult top = t.render(cam, o);
    glm::ivec3 clear = px(top, static_cast<int>((-50 + 256) / 8), 18), solid = px(top, static_cast<int>((50 + 256) / 8), 18);
    EXPECT_GT(solid.r, 50);
    EXPECT_EQ(solid.g, 0);  // the red plate
    if (alpha_test) {
      EXPECT_GT(clear.g, 50) << "the white floor";
    } else {
      EXPECT_EQ(clear.g, 0);
    }
  }
}

TEST(Tracer, LightsOutOfReachCostNoRays) {
  scene::Scene s = lit_floor();
  s.lights.erase(s.lights.begin(), s.lights.begin() + 3);  // only the far light
  Tracer t(s, {});
  TraceOptions o = small();
  TraceResult r = t.render(s.camera, o);
  EXPECT_EQ(r.stats.shadow_rays, 0u);
  EXPECT_GT(r.stats.primary_rays, 0u);
  s.lights.push_back(light({0, 0, 300}, glm::vec3(1), 600, 4));
  Tracer t2(s, {});
  EXPECT_GT(t2.render(s.camera, o).stats.shadow_rays, 0u);
}

TEST(Tracer, PerObjectLightChoiceFollowsSelectLights) {
  scene::Scene s = lit_floor();
  s.environment.fog = false;
  Tracer t(s, {});
  TraceOptions o = small();
  o.shadows = Shadows::None;
  o.light_mode = scene::LightMode::PerObject;
  o.max_lights = 1;
  TraceResult r = t.render(s.camera, o);
  std::vector<int> chosen =
      scene::select_lights(s, o.light_mode, o.attenuation, s.bounds(), s.camera.position, o.max_lights);
  ASSERT_EQ(chosen.size(), 1u);
  o.light_mode = scene::LightMode::All;
  TraceResult all = t.render(s.camera, o);
  EXPECT_NE(r.rgba8, all.rgba8);
  // The pixel at the centre, against the model with the chosen list.
  Tracer::Ray ray = Tracer::camera_ray(s.camera, o.width, o.height, 32.5f, 18.5f);
  glm::vec3 p = ray.origin + (-ray.origin.z / ray.dir.z) * ray.dir;
  glm::vec4 vc(0.5f + p.x / 8000, 0.5f + p.y / 8000, 0.6f, 1.0f);
  glm::vec3 want = scene::direct_lighting(s, o.attenuation, scene::surface_colors(s.materials[0], &vc), p, {0, 0, 1}, chosen);
  glm::ivec3 got = px(r, 32, 18);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], scene::to_byte(want[k]), 1);
}

TEST(Tracer, BouncesAddLightAndMisAgreesWithNextEventAlone) {
  // A corner: floor and a red wall, a big light near both.
  scene::Scene s;
  int floor = add_mesh(s, quad({-500, -500, 0}, {1000, 0, 0}, {0, 1000, 0}));
  int wall = add_mesh(s, quad({-500, 0, 0}, {1000, 0, 0}, {0, 0, 600}));  // faces -y
  scene::Material white, red;
  white.diffuse = white.ambient = glm::vec3(0.8f);
  red.diffuse = red.ambient = {0.9f, 0.1f, 0.1f};
  place(s, floor, add_material(s, white));
  place(s, wall, add_material(s, red));
  s.environment.ambient = glm::vec3(0);
  s.environment.sun_color = glm::vec3(0);
  s.lights.push_back(light({0, -150, 120}, glm::vec3(0.25f), 1500, 60));
  s.camera.position = {0, -900, 400};
  s.camera.target = {0, 0, 100};
  Tracer t(s, {});
  TraceOptions o = small(32, 18);
  o.spp = 64;
  o.light_samples = 2;
  TraceResult b0 = t.render(s.camera, o);
  o.bounces = 2;
  TraceResult b2 = t.render(s.camera, o);
  EXPECT_GT(b2.stats.bounce_rays, 0u);
  o.mis = false;
  TraceResult nee = t.render(s.camera, o);
  double add_mis = 0, add_nee = 0, red_tint = 0;
  for (int y = 0; y < 18; ++y)
    for (int x = 0; x < 32; ++x) {
      for (int k = 0; k < 3; ++k) {
        ASSERT_GE(b2.color.at(x, y)[k], b0.color.at(x, y)[k] - 1e-6f);
        add_mis += b2.color.at(x, y)[k] - b0.color.at(x, y)[k];
        add_nee += nee.color.at(x, y)[k] - b0.color.at(x, y)[k];
      }
      red_tint += (b2.color.at(x, y)[0] - b0.color.at(x, y)[0]) - (b2.color.at(x, y)[2] - b0.color.at(x, y)[2]);
    }
  EXPECT_GT(add_mis, 0.0);
  EXPECT_NEAR(add_mis, add_nee, 0.05 * add_nee);
  EXPECT_GT(red_tint, 0.0) << "the red wall bleeds onto the floor";
}

TEST(CameraRays, FourAtOnceAreTheSingleRays) {
  // The renderer makes its perspective rays four at a time; the tests and
  // benchmarks make theirs one at a time. They must be the same rays.
  auto same = [](float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    scene::Camera c;
    float t = static_cast<float>(trial);
    c.position = {std::sin(t) * 3000.0f, std::cos(t * 1.3f) * 2000.0f, 100.0f + 50.0f * t};
    c.target = c.position + glm::vec3(std::cos(t * 0.7f), std::sin(t * 0.9f), std::sin(t * 0.3f) - 0.2f);
    c.fov_degrees = 30.0f + t * 0.5f;
    c.near_plane = 1.0f + t;
    c.far_plane = 50000.0f;
    c.orthographic = trial % 10 == 9;
    c.ortho_height = 800.0f;
    const int w = 320 + trial, h = 180 + trial / 2;
    float x[4], y[4];
    for (int j = 0; j < 4; ++j) {
      x[j] = static_cast<float>((trial * 37 + j * 11) % w) + 0.25f * static_cast<float>(j);
      y[j] = static_cast<float>((trial * 53 + j * 7) % h) + 0.5f;
    }
    Tracer::Ray four[4];
    Tracer::camera_rays4(c, w, h, x, y, four);
    for (int j = 0; j < 4; ++j) {
      Tracer::Ray one = Tracer::camera_ray(c, w, h, x[j], y[j]);
      for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(same(four[j].origin[k], one.origin[k])) << trial << " lane " << j;
        ASSERT_TRUE(same(four[j].dir[k], one.dir[k])) << trial << " lane " << j << " axis " << k;
      }
      ASSERT_TRUE(same(four[j].tnear, one.tnear)) << trial;
      ASSERT_TRUE(same(four[j].tfar, one.tfar)) << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 800);
}

}  // namespace
}  // namespace lx::trace
