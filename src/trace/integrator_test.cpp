#include "trace/integrator.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

#include "trace/packet_check.h"
#include "trace/test_scenes.h"

namespace lx::trace {
namespace {

using namespace testing;

// The room with what sends lanes down the general path too: a blended pane,
// a one-sided quad seen from behind (culled), a two-sided textured quad, and
// a coplanar overlay.
scene::Scene mixed_scene(MemoryTextures& tex) {
  scene::Scene s = room_scene(3, 12, 5);
  // Instances 1-9 are blobs of mesh 1 (1, 2, 3 and 7 in view). Vertex
  // colours on it, taken three ways by their materials; one blob mirrored;
  // one of a copy without normals, mirrored and two-sided, so that it shows
  // its back faces.
  scene::Mesh& blob = s.meshes[1];
  for (const glm::vec3& p : blob.positions)
    blob.colors.push_back({0.5f + 0.5f * std::sin(p.x * 0.05f), 0.5f + 0.5f * std::cos(p.y * 0.07f), 0.6f, 0.9f});
  scene::Mesh flat = blob;
  flat.normals.clear();
  int flat_mesh = add_mesh(s, flat);
  scene::Material vc_ambient, vc_emissive, unlit, both_sides;
  both_sides.two_sided = true;
  vc_ambient.vertex_colors = scene::VertexColorMode::AmbientDiffuse;
  vc_emissive.vertex_colors = scene::VertexColorMode::Emissive;
  vc_emissive.emissive = glm::vec3(0.3f);
  unlit.lighting = false;
  s.instances[2].material = add_material(s, vc_ambient);
  s.instances[3].material = add_material(s, vc_emissive);
  s.instances[4].material = add_material(s, unlit);
  const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), {-1.0f, 1.0f, 1.0f});
  s.instances[1].transform = s.instances[1].transform * mirror;
  s.instances[7].mesh = flat_mesh;
  s.instances[7].material = add_material(s, both_sides);
  s.instances[7].transform = s.instances[7].transform * mirror;
  std::vector<uint8_t> rgba(16 * 16 * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<uint8_t>((i * 37) % 251);
  int t = tex.add(s, "checker", 16, 16, rgba);
  scene::Material textured;
  textured.two_sided = true;
  textured.textures[static_cast<size_t>(scene::TextureSlot::Base)].texture = t;
  scene::Material glass;
  glass.alpha_mode = scene::AlphaMode::Blend;
  glass.alpha = 0.4f;
  scene::Material one_sided;
  int a = add_mesh(s, quad({-1500, -1200, 50}, {600, 0, 0}, {0, 0, 600}));    // faces -y: seen from its front
  int b = add_mesh(s, quad({-600, -1300, 50}, {0, 0, 600}, {600, 0, 0}));     // faces +y: seen from behind
  int c = add_mesh(s, quad({-1000, -500, 2}, {1500, 0, 0}, {0, 1500, 0}));
  place(s, a, add_material(s, textured));
  // Mirrored onto itself (x -> -600 - x), which turns its faces over.
  place(s, b, add_material(s, one_sided),
        glm::translate(glm::mat4(1.0f), {-600, 0, 0}) * glm::scale(glm::mat4(1.0f), {-1, 1, 1}));
  place(s, a, add_material(s, glass), glm::translate(glm::mat4(1.0f), {300, -200, 0}));
  int floor = add_material(s, scene::Material{});
  place(s, c, floor);
  place(s, c, add_material(s, textured));
  s.instances.back().overlay_of = static_cast<int>(s.instances.size()) - 2;
  return s;
}

bool same(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// resolve_camera_packet shades the plain lanes of a packet its own way and
// hands the rest to resolve_camera_sample; every lane must come out as
// resolve_camera_sample alone gives it, bit for bit.
TEST(CameraPacket, EveryLaneIsTheSingleSampleResult) {
  MemoryTextures tex;
  scene::Scene s = mixed_scene(tex);
  TraceScene ts(s, tex.decoder());
  // Unshadowed (eight lanes at a time where the CPU has AVX2) with and
  // without fog, clamping and per-object light lists; soft shadows.
  struct Case {
    Shadows shadows;
    bool fog, clamp;
    scene::LightMode mode;
    scene::Attenuation attenuation;
  };
  using scene::Attenuation, scene::LightMode;
  for (const Case& c : {Case{Shadows::None, false, true, LightMode::All, Attenuation::Vanilla},
                        Case{Shadows::None, true, false, LightMode::All, Attenuation::Physical},
                        Case{Shadows::None, true, true, LightMode::PerObject, Attenuation::OpenMW},
                        Case{Shadows::Soft, false, true, LightMode::All, Attenuation::Vanilla}}) {
    const Shadows shadows = c.shadows;
    s.environment.fog = c.fog;
    s.environment.fog_color = {0.3f, 0.3f, 0.4f};
    s.environment.fog_start = 1500.0f;
    s.environment.fog_end = 5000.0f;
    TraceOptions o = small(96, 54);
    o.shadows = shadows;
    o.light_samples = 2;
    o.clamp_lighting = c.clamp;
    o.light_mode = c.mode;
    o.attenuation = c.attenuation;
    LightSetup ls = lights_for(ts, o);
    RenderContext ctx = context_for(ts, o, ls, s.camera);
    int lanes = 0, hits = 0;
    std::map<unsigned, int> by_instance;
    for (int by = 0; by < o.height; by += 4)
      for (int bx = 0; bx < o.width; bx += 4) {
        PacketAndSingle r = packet_and_single(ctx, s.camera, bx, by, glm::vec3(0.25f));
        for (int k = 0; k < 16; ++k) {
          ASSERT_TRUE(same(r.packet[k], r.single[k])) << "shadows " << shadows_name(shadows) << " fog "
                                                      << s.environment.fog << " pixel " << bx + k % 4 << ","
                                                      << by + k / 4;
          hits += r.hit[k].hit;
          if (r.hit[k].hit) ++by_instance[r.hit[k].instance];
          ++lanes;
        }
        EXPECT_EQ(r.packet_rays.primary, r.single_rays.primary);
        EXPECT_EQ(r.packet_rays.shadow, r.single_rays.shadow);
      }
    EXPECT_EQ(lanes, 96 * 56);
    EXPECT_GT(hits, lanes * 9 / 10);
    // Both paths were taken: the plain room and blobs, and each special case.
    const unsigned first_extra = static_cast<unsigned>(s.instances.size()) - 5;
    EXPECT_GT(by_instance[0], 100);
    for (unsigned i : {1u, 2u, 3u, 7u}) EXPECT_GT(by_instance[i], 10) << "blob " << i;
    for (unsigned i = first_extra; i < first_extra + 4; ++i) EXPECT_GT(by_instance[i], 10) << "instance " << i;
  }
}

}  // namespace
}  // namespace lx::trace
