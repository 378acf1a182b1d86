// The sample data set through the whole world path: plugins merged with the
// patch, every cell built into a scene, every model and texture found in
// the archive. Expected counts come from the sample's manifest.
#include <gtest/gtest.h>

#include "core/test_support.h"
#include "lx/cli_test_support.h"
#include "lx/world_loader.h"
#include "sample/sample.h"
#include "tes3/cell_builder.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

struct SampleWorld {
  test::TempDir dir;
  sample::Manifest manifest = sample::write_sample(dir.path());
  std::string cfg = (dir / std::string(sample::kConfigName)).string();
};

scene::Scene build(const SampleWorld& w, const std::string& cell, tes3::BuildReport& report) {
  std::ostringstream out, err;
  cli::Context ctx{out, err};
  cli::DataOptions opts;
  opts.openmw_cfg = w.cfg;
  cli::LoadedWorld lw = cli::load_world(opts, ctx);
  EXPECT_EQ(ctx.status, 0) << err.str();
  tes3::ModelLibrary library(*lw.vfs);
  return tes3::build_cell(*lw.world, *lw.vfs, library, tes3::CellSpec::parse(cell), {}, report);
}

TEST(WorldCli, EverySampleCellBuildsWithEveryModelAndTexture) {
  SampleWorld w;
  for (const sample::CellManifest& c : w.manifest.cells) {
    std::string id = c.interior ? c.name : std::to_string(c.grid_x) + "," + std::to_string(c.grid_y);
    auto r = test::run_lx({"scene", "--openmw-cfg", w.cfg, "--cell", id, "--json"});
    ASSERT_EQ(r.code, 0) << id << ": " << r.err;
    nlohmann::json j = r.json();
    EXPECT_TRUE(j["missing"].empty()) << id << ": " << j["missing"].dump();
    EXPECT_EQ(j["lights"], c.lights_after_patch) << id;
    EXPECT_EQ(j["references"].get<size_t>() + j["skipped"].get<size_t>(), c.refs_after_patch) << id;
    EXPECT_GT(j["instances"].get<size_t>(), 0u) << id;
    EXPECT_GT(j["triangles"].get<size_t>(), 0u) << id;
    EXPECT_TRUE(r.err.empty()) << id << ": " << r.err;
  }
}

TEST(WorldCli, TheHallCarriesThePatch) {
  SampleWorld w;
  tes3::BuildReport report;
  scene::Scene s = build(w, std::string(sample::kHallName), report);
  const sample::CellManifest* hall = w.manifest.cell(sample::kHallName);
  ASSERT_NE(hall, nullptr);
  EXPECT_EQ(s.lights.size(), sample::kHallLights);
  EXPECT_EQ(report.references, hall->refs_after_patch - report.skipped);
  EXPECT_TRUE(report.missing_models.empty());
  EXPECT_TRUE(report.missing_textures.empty());
  for (const auto& i : s.instances) EXPECT_FALSE(i.placeholder) << i.source;

  // The patch's new light is there once; the recoloured one is amber now
  // (red above green), where the master made it green.
  size_t teal = 0, recoloured = 0;
  for (const auto& l : s.lights) {
    if (l.name == sample::kPatchNewLight) ++teal;
    if (l.name == sample::kPatchRecolouredLight) {
      ++recoloured;
      EXPECT_GT(l.color.r, l.color.g) << "the patch's colour did not win";
    }
  }
  EXPECT_EQ(teal, 1u);
  EXPECT_GE(recoloured, 1u);
  // Deleted references are gone, the patch's own are placed.
  for (const auto& d : w.manifest.patch.deleted_refs) EXPECT_EQ(d.cell, sample::kHallName);
  size_t patch_refs = 0;
  for (const auto& a : w.manifest.patch.added_refs)
    for (const auto& i : s.instances)
      if (i.source == a.id) {
        ++patch_refs;
        break;
      }
  EXPECT_EQ(patch_refs, w.manifest.patch.added_refs.size() - 1) << "every added model reference (the light has none)";
}

TEST(WorldCli, TheExteriorHasTerrainAndWater) {
  SampleWorld w;
  tes3::BuildReport report;
  tes3::CellSpec spec = tes3::CellSpec::parse("0,0");
  std::ostringstream out, err;
  cli::Context ctx{out, err};
  cli::DataOptions opts;
  opts.openmw_cfg = w.cfg;
  cli::LoadedWorld lw = cli::load_world(opts, ctx);
  tes3::ModelLibrary library(*lw.vfs);
  tes3::BuildOptions bo;
  bo.radius = 1;
  scene::Scene s = tes3::build_cell(*lw.world, *lw.vfs, library, spec, bo, report);
  EXPECT_FALSE(s.environment.interior);
  EXPECT_TRUE(s.environment.water_height.has_value());
  scene::Bounds b = s.bounds();
  // Nine 8192-unit cells.
  EXPECT_GE(b.max.x - b.min.x, 3 * 8192.0f - 1.0f);
  EXPECT_GE(b.max.y - b.min.y, 3 * 8192.0f - 1.0f);
  EXPECT_TRUE(report.missing_textures.empty());
}

}  // namespace
}  // namespace lx
