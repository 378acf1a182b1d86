// What the tracer does with geometry and materials: culling, blending,
// instancing, textures, and input it has to refuse or work around.
#include "trace/trace.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "trace/test_scenes.h"

namespace lx::trace {
namespace {

using namespace testing;

TEST(TracerScene, TextureReadsUprightAtOneTexelPerPixel) {
  scene::Scene s;
  MemoryTextures tex;
  std::vector<uint8_t> rgba;
  for (int y = 0; y < 36; ++y)
    for (int x = 0; x < 64; ++x)
      rgba.insert(rgba.end(), {static_cast<uint8_t>(x * 4), static_cast<uint8_t>(y * 7), static_cast<uint8_t>((x ^ y) & 255), 255});
  scene::Material m;
  m.lighting = false;
  m.emissive = glm::vec3(1.0f);
  m.slot(scene::TextureSlot::Base).texture = tex.add(s, "t", 64, 36, rgba);
  scene::Mesh q;
  q.positions = {{-32, -18, 0}, {32, -18, 0}, {32, 18, 0}, {-32, 18, 0}};
  q.uvs = {{{0, 1}, {1, 1}, {1, 0}, {0, 0}}};  // v = 0 at the top (+y)
  q.indices = {0, 1, 2, 0, 2, 3};
  q.compute_bounds();
  place(s, add_mesh(s, q), add_material(s, m));
  s.camera.position = {0, 0, 100};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.orthographic = true;
  s.camera.ortho_height = 36;
  Tracer t(s, tex.decoder());
  TraceOptions o = small();
  o.shadows = Shadows::None;
  TraceResult r = t.render(s.camera, o);
  int off = 0;
  for (size_t i = 0; i < rgba.size(); ++i) off += std::abs(int(r.rgba8[i]) - int(rgba[i])) > 1;
  EXPECT_EQ(off, 0);
  EXPECT_EQ(px(r, 10, 3), glm::ivec3(40, 21, 9));

  // Glow adds after the clamp.
  scene::Material g = m;
  std::vector<uint8_t> grey(64 * 36 * 4, 102);
  g.slot(scene::TextureSlot::Glow).texture = tex.add(s, "glow", 64, 36, grey);
  s.materials[0] = g;
  Tracer t2(s, tex.decoder());
  TraceResult r2 = t2.render(s.camera, o);
  EXPECT_EQ(px(r2, 10, 3), glm::ivec3(142, 123, 111));
  EXPECT_NEAR(r2.color.at(63, 0)[0], 252 / 255.0f + 0.4f, 1e-3f);  // past 1 in the float image
  EXPECT_EQ(px(r2, 63, 0).r, 255);
}

// A coplanar overlay (terrain layers) is composited at the base's hits with
// its vertex alpha, though Embree never sees it; overlays that do not share
// the base's triangles are refused with a warning.
TEST(TracerScene, OverlaysBlendOverTheirBaseWithVertexAlpha) {
  scene::Scene s;
  scene::Mesh base = quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0});
  scene::Mesh over = base;
  // Alpha 0 on the left edge, 1 on the right.
  over.colors = {{1, 1, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 0}};
  scene::Material red, green;
  red.lighting = green.lighting = false;
  red.emissive = {1, 0, 0};
  green.emissive = {0, 1, 0};
  green.vertex_colors = scene::VertexColorMode::AmbientDiffuse;
  green.alpha_mode = scene::AlphaMode::Blend;
  green.depth_write = false;
  green.sort = false;
  place(s, add_mesh(s, base), add_material(s, red));
  place(s, add_mesh(s, over), add_material(s, green));
  s.instances[1].overlay_of = 0;
  s.camera.position = {0, 0, 100};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.orthographic = true;
  s.camera.ortho_height = 100;
  Tracer t(s, {});
  EXPECT_EQ(t.triangle_count(), 2u) << "the overlay is not in the BVH";
  TraceOptions o = small(100, 100);
  o.shadows = Shadows::None;
  o.spp = 1;
  TraceResult r = t.render(s.camera, o);
  glm::ivec3 left = px(r, 2, 50), mid = px(r, 50, 50), right = px(r, 97, 50);
  EXPECT_GT(left.r, 240);
  EXPECT_LT(left.g, 15);
  EXPECT_NEAR(mid.r, 128, 4);
  EXPECT_NEAR(mid.g, 128, 4);
  EXPECT_GT(right.g, 240);
  EXPECT_TRUE(t.warnings().empty());

  scene::Mesh other = quad({-50, -50, 0}, {50, 0, 0}, {0, 100, 0});
  s.instances[1].mesh = add_mesh(s, other);
  Tracer t2(s, {});
  ASSERT_FALSE(t2.warnings().empty());
  EXPECT_NE(t2.warnings()[0].find("not the base's"), std::string::npos) << t2.warnings()[0];
}

TEST(TracerScene, BackFacesAreCulledUnlessTwoSided) {
  scene::Scene s;
  int up = add_mesh(s, quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0}));
  scene::Material m;
  m.lighting = false;
  m.emissive = glm::vec3(1.0f);
  int mat = add_material(s, m);
  m.two_sided = true;
  int two = add_material(s, m);
  place(s, up, mat);  // faces the camera
  place(s, up, mat, glm::translate(glm::mat4(1), glm::vec3(200, 0, 0)) * glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1)));
  place(s, up, two, glm::translate(glm::mat4(1), glm::vec3(-200, 0, 0)) * glm::rotate(glm::mat4(1), 3.14159265f, glm::vec3(1, 0, 0)));
  place(s, up, mat, glm::translate(glm::mat4(1), glm::vec3(0, 200, 0)) * glm::rotate(glm::mat4(1), 3.14159265f, glm::vec3(1, 0, 0)));
  s.camera.position = {0, 0, 500};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.orthographic = true;
  s.camera.ortho_height = 600;
  Tracer t(s, {});
  TraceOptions o = small(60, 60);
  o.shadows = Shadows::None;
  TraceResult r = t.render(s.camera, o);
  auto at = [&](float wx, float wy) { return px(r, int((wx + 300) / 10), int((300 - wy) / 10)).r; };
  EXPECT_EQ(at(0, 0), 255);      // front face
  EXPECT_EQ(at(200, 0), 0);      // mirrored: its winding turns over, culled
  EXPECT_EQ(at(-200, 0), 255);   // turned over but two-sided
  EXPECT_EQ(at(0, 200), 0);      // turned over, culled
  EXPECT_EQ(r.stats.primary_rays, 60u * 60u + 2u * 100u);  // the culled ones go on past
}

TEST(TracerScene, BlendedSurfacesComposite) {
  scene::Scene s;
  int q = add_mesh(s, quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0}));
  scene::Material floor;
  floor.lighting = false;
  floor.emissive = {0, 0, 1};
  scene::Material glass = floor;
  glass.emissive = {1, 0, 0};
  glass.alpha = 0.5f;
  glass.alpha_mode = scene::AlphaMode::Blend;
  scene::Material glow = glass;
  glow.dst_blend = scene::BlendFactor::One;
  place(s, q, add_material(s, floor), glm::scale(glm::mat4(1), glm::vec3(10, 10, 1)));
  place(s, q, add_material(s, glass), glm::translate(glm::mat4(1), glm::vec3(-100, 0, 10)));
  place(s, q, add_material(s, glow), glm::translate(glm::mat4(1), glm::vec3(100, 0, 10)));
  s.camera.position = {0, 0, 500};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.orthographic = true;
  s.camera.ortho_height = 360;
  Tracer t(s, {});
  TraceOptions o = small();
  o.shadows = Shadows::None;
  TraceResult r = t.render(s.camera, o);
  auto at = [&](float wx) { return px(r, int((wx + 320) / 10), 18); };
  EXPECT_EQ(at(-100), glm::ivec3(128, 0, 128));  // src alpha over
  EXPECT_EQ(at(100), glm::ivec3(128, 0, 255));   // additive: 0.5 red + blue
  EXPECT_EQ(at(250), glm::ivec3(0, 0, 255));
}

TEST(TracerScene, InstancesShareOneMesh) {
  scene::Scene s;
  int b = add_mesh(s, box({-10, -10, -10}, {10, 10, 10}));
  scene::Material m;
  m.lighting = false;
  m.emissive = glm::vec3(1);
  int mat = add_material(s, m);
  for (int i = 0; i < 3; ++i) place(s, b, mat, glm::translate(glm::mat4(1), glm::vec3(-60 + 60 * i, 0, 0)));
  s.camera.position = {0, -300, 0};
  s.camera.target = {0, 0, 0};
  s.camera.orthographic = true;
  s.camera.ortho_height = 90;
  Tracer t(s, {});
  EXPECT_EQ(t.triangle_count(), 36u);
  TraceOptions o = small(160, 90);
  o.shadows = Shadows::None;
  TraceResult r = t.render(s.camera, o);
  for (float wx : {-60.0f, 0.0f, 60.0f}) EXPECT_EQ(px(r, int(wx + 80), 45).r, 255) << wx;
  EXPECT_EQ(px(r, 110, 45).r, 0);
}

TEST(TracerScene, BadInputIsReportedNotFatal) {
  scene::Scene s = penumbra_scene(8);
  MemoryTextures tex;
  scene::Material m;
  m.slot(scene::TextureSlot::Base).texture = tex.add(s, "textures\\missing.dds", 1, 1, {0, 0, 0, 255});
  tex.by_name.clear();  // the decoder will throw for it
  m.slot(scene::TextureSlot::Dark).texture = 77;
  s.materials[0] = m;
  place(s, 42, 0, glm::mat4(1), "BadRef");
  place(s, 0, 9, glm::translate(glm::mat4(1), glm::vec3(0, 0, -100)));  // hidden under the floor
  place(s, 0, 0, glm::mat4(0));
  scene::Mesh broken = quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, "broken");
  broken.indices.push_back(7);
  broken.indices.push_back(8);
  broken.indices.push_back(9);
  broken.normals.pop_back();
  place(s, add_mesh(s, broken), 0, glm::translate(glm::mat4(1), glm::vec3(5000, 0, 0)));
  Tracer t(s, tex.decoder());
  std::string all;
  for (const auto& w : t.warnings()) all += w + "\n";
  for (const char* want : {"missing.dds", "texture 77", "mesh 42", "BadRef", "material 9", "singular", "broken", "past 4",
                           "3 normals"})
    EXPECT_NE(all.find(want), std::string::npos) << want << " in\n" << all;
  TraceOptions o = small();
  TraceResult r = t.render(s.camera, o);
  glm::ivec3 lit = px(r, 63, 18);  // the magenta placeholder, lit
  EXPECT_GT(lit.r, 50);
  EXPECT_EQ(lit.g, 0);
  EXPECT_EQ(lit.b, lit.r);
}

TEST(TracerScene, OptionsAndCameraAreChecked) {
  scene::Scene s = penumbra_scene(8);
  Tracer t(s, {});
  auto bad = [&](auto&& change) {
    TraceOptions o = small();
    scene::Camera c = s.camera;
    change(o, c);
    EXPECT_THROW(t.render(c, o), Error);
  };
  bad([](TraceOptions& o, scene::Camera&) { o.width = 0; });
  bad([](TraceOptions& o, scene::Camera&) { o.spp = 0; });
  bad([](TraceOptions& o, scene::Camera&) { o.light_samples = 0; });
  bad([](TraceOptions& o, scene::Camera&) { o.bounces = -1; });
  bad([](TraceOptions& o, scene::Camera&) { o.light_size = -1.0f; });
  bad([](TraceOptions&, scene::Camera& c) { c.target = c.position; });
  bad([](TraceOptions&, scene::Camera& c) {
    c.orthographic = false;
    c.fov_degrees = 0;
  });
  bad([](TraceOptions&, scene::Camera& c) { c.far_plane = c.near_plane; });
  EXPECT_EQ(parse_shadows("soft"), Shadows::Soft);
  EXPECT_EQ(parse_area_mode("soft-shadow"), AreaMode::SoftShadow);
  EXPECT_EQ(parse_light_pick("one"), LightPick::One);
  EXPECT_EQ(light_pick_name(LightPick::Every), "every");
  EXPECT_FALSE(parse_light_pick("all"));
  EXPECT_EQ(parse_light_sampling("uniform-area"), LightSampling::UniformArea);
  EXPECT_EQ(parse_sequence("random"), SampleSequence::Random);
  EXPECT_EQ(parse_sequence("sobol-owen"), SampleSequence::SobolOwen);
  EXPECT_EQ(sequence_name(SampleSequence::Sobol), "sobol");
  EXPECT_FALSE(parse_shadows("fuzzy"));
}

TEST(TracerScene, ProgressCanStopTheRender) {
  scene::Scene s = penumbra_scene(8);
  Tracer t(s, {});
  TraceOptions o = small();
  o.threads = 1;
  int calls = 0;
  TraceResult r = t.render(s.camera, o, [&](const TraceProgress& p) {
    ++calls;
    EXPECT_GT(p.stats.rays(), 0u);
    return calls < 3;
  });
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(calls, 3);
  EXPECT_GE(r.stats.primary_rays, 3u * 64u);  // three tiles of at least 16 x 4
  EXPECT_LT(r.stats.primary_rays, 64u * 36u);
}

}  // namespace
}  // namespace lx::trace
