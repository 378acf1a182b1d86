// The tracer's camera packets (trace/packet_lanes.cpp shades eight lanes at
// a time, integrator.cpp the rest) against its one-sample path, on the
// sample hall and on real cells: every pixel's colour must be the same
// float, bit for bit. Here rather than in trace/, because building a cell
// needs the layers above the tracer. The synthetic cases (fog, vertex
// colours, mirrored and normal-less meshes) are trace/integrator_test.cpp's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/test_support.h"
#include "engine/cell_scene.h"
#include "sample/sample.h"
#include "scene/camera.h"
#include "tes3/textures.h"
#include "trace/integrator.h"
#include "trace/render_context.h"

namespace lx::engine {
namespace {

using namespace lx::trace;

// Unshadowed, at 320 x 180 from the automatic view: as the tracer itself
// does, and with the physical falloff, no clamping and fog.
void expect_packets_match(scene::Scene& s, const std::string& what) {
  s.camera = scene::frame_camera(s, scene::View::Auto, 16.0f / 9.0f);
  TraceScene ts(s, tes3::texture_decoder());
  for (bool physical : {false, true}) {
    TraceOptions o;
    o.width = 320;
    o.height = 180;
    o.shadows = Shadows::None;
    if (physical) {
      o.attenuation = scene::Attenuation::Physical;
      o.clamp_lighting = false;
      s.environment.fog = true;
      s.environment.fog_start = 100.0f;
      s.environment.fog_end = 3000.0f;
    }
    LightSetup ls;
    std::vector<LightReach> reach;
    for (size_t i = 0; i < s.lights.size(); ++i)
      reach.push_back({static_cast<int>(i), s.lights[i].position,
                       scene::influence_radius(o.attenuation, s.lights[i].radius)});
    ls.emitter_radius.assign(s.lights.size(), 0.0f);
    ls.grid = LightGrid(reach);
    ls.table = LightTable(s.lights, o.attenuation);
    RenderContext ctx{ts, o, ls};
    ctx.camera_position = s.camera.position;
    ctx.sun_direction = glm::normalize(s.environment.sun_direction);
    ctx.cone_spread = 2.0f * std::tan(glm::radians(s.camera.fov_degrees) * 0.5f) / static_cast<float>(o.height);
    int hits = 0, differ = 0;
    for (int by = 0; by < o.height; by += 4)
      for (int bx = 0; bx < o.width; bx += 4) {
        Tracer::Ray rays[16];
        Hit hit[16];
        PixelSampler samplers[16];
        glm::vec3 packet[16], single[16];
        for (int k = 0; k < 16; ++k) {
          rays[k] = Tracer::camera_ray(s.camera, o.width, o.height, bx + k % 4 + 0.5f, by + k / 4 + 0.5f);
          packet[k] = single[k] = glm::vec3(0.0f);
        }
        intersect_packet(ts, rays, 16, hit, ctx.cone_width, ctx.cone_spread);
        RayCounters a, b;
        resolve_camera_packet(ctx, rays, hit, 16, samplers, 0, packet, a);
        for (int k = 0; k < 16; ++k) {
          single[k] += resolve_camera_sample(ctx, rays[k], hit[k], samplers[k], 0, b);
          hits += hit[k].hit;
          differ += std::memcmp(&packet[k], &single[k], sizeof packet[k]) != 0;
        }
      }
    EXPECT_EQ(differ, 0) << what << (physical ? ", physical, fog" : "");
    EXPECT_GT(hits, 1000) << what;  // the view shows the cell
  }
}

TEST(TracePackets, TheSampleHallIsTheOneSamplePath) {
  test::TempDir dir;
  sample::write_sample(dir.path());
  DataSources src;
  src.openmw_cfg = (dir / std::string(sample::kConfigName)).string();
  Diagnostics diag;
  BuiltScene b = build_cell_scene(src, std::string(sample::kHallName), {}, diag);
  expect_packets_match(b.scene, "the sample hall");
}

TEST(TracePackets, RealCellsAreTheOneSamplePath) {
  LX_REQUIRE_REALDATA(root);
  DataSources src;
  src.data = {(root / "mods" / "oaab" / "Data Files").string()};
  src.content = {"OAAB_Data.esm", "OAAB_Cells.ESP"};
  for (const char* cell : {"OAAB_Oblivion", "OAAB_Water", "OAAB_Helper", "OAAB_Dwemer", "OAAB_CaveKwama"}) {
    Diagnostics diag;  // Morrowind.esm is never here: its references stay unresolved
    BuiltScene b = build_cell_scene(src, cell, {}, diag);
    expect_packets_match(b.scene, cell);
  }
}

}  // namespace
}  // namespace lx::engine
