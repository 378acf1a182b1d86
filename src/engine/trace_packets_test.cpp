// The tracer's camera packets (trace/packet_lanes.cpp shades eight lanes at
// a time, integrator.cpp the rest) against its one-sample path, on the
// sample hall and on real cells: every pixel's colour must be the same
// float, bit for bit. Here rather than in trace/, because building a cell
// needs the layers above the tracer. The synthetic cases (fog, vertex
// colours, mirrored and normal-less meshes) are trace/integrator_test.cpp's.
#include <gtest/gtest.h>

#include <cstring>

#include "core/test_support.h"
#include "engine/cell_scene.h"
#include "sample/sample.h"
#include "scene/camera.h"
#include "tes3/textures.h"
#include "trace/packet_check.h"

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
    LightSetup ls = testing::lights_for(ts, o);
    RenderContext ctx = testing::context_for(ts, o, ls, s.camera);
    int hits = 0, differ = 0;
    for (int by = 0; by < o.height; by += 4)
      for (int bx = 0; bx < o.width; bx += 4) {
        testing::PacketAndSingle r = testing::packet_and_single(ctx, s.camera, bx, by, glm::vec3(0.0f));
        for (int k = 0; k < 16; ++k) {
          hits += r.hit[k].hit;
          differ += std::memcmp(&r.packet[k], &r.single[k], sizeof r.packet[k]) != 0;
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
