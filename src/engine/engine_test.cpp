// The engine layer on the sample data set: data sources to a VFS and a
// world, a cell and a model to scenes, a scene to pictures. Expected
// counts come from the sample's manifest and constants (sample/sample.h).
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "core/test_support.h"
#include "engine/cell_scene.h"
#include "engine/data_sources.h"
#include "engine/scene_renderer.h"
#include "engine/world_loader.h"
#include "sample/sample.h"
#include "scene/camera.h"

namespace lx::engine {
namespace {

struct Sample {
  test::TempDir dir;
  sample::Manifest manifest = sample::write_sample(dir.path());
  DataSources sources() const {
    DataSources s;
    s.openmw_cfg = (dir / std::string(sample::kConfigName)).string();
    return s;
  }
};

TEST(DataSources, NamedFoldersComeAfterTheConfigurationSoThatTheyWin) {
  Sample s;
  test::TempDir extra;
  DataSources src = s.sources();
  EXPECT_FALSE(src.empty());
  EXPECT_TRUE(DataSources{}.empty());
  src.data.push_back(extra.path().string());
  vfs::Config cfg = config_of(src);
  ASSERT_GE(cfg.data_dirs.size(), 2u);
  EXPECT_EQ(cfg.data_dirs.back(), extra.path());
  EXPECT_EQ(cfg.content.size(), 2u);  // the sample's plugin and its patch, from openmw.cfg
}

TEST(DataSources, AnUnknownEncodingOrNoFolderIsAnError) {
  DataSources src;
  src.data.push_back("/nonexistent");
  src.encoding = "koi8";
  EXPECT_THROW(config_of(src), Error);
  Diagnostics diag;
  EXPECT_THROW(open_vfs(DataSources{}, diag), Error);
}

TEST(DataSources, AMissingFolderIsReportedAndTheRestIsKept) {
  Sample s;
  DataSources src = s.sources();
  src.data.push_back((s.dir / "no_such_folder").string());
  Diagnostics diag;
  vfs::Vfs v = open_vfs(src, diag);
  EXPECT_EQ(diag.warnings.size() + diag.errors.size(), 1u);
  std::string all = diag.warnings.empty() ? diag.errors[0] : diag.warnings[0];
  EXPECT_NE(all.find("no_such_folder"), std::string::npos) << all;
  EXPECT_TRUE(v.exists(s.manifest.models.front()));
}

TEST(WorldLoader, NoSourcesMeansTheSampleWrittenWhereAsked) {
  test::TempDir dir;
  Diagnostics diag;
  LoadedWorld lw = load_world(DataSources{}, diag, dir / "sample");
  EXPECT_TRUE(lw.sample);
  EXPECT_TRUE(diag.errors.empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "sample" / std::string(sample::kEsmName)));
  EXPECT_TRUE(lw.world->interior(sample::kHallName) != nullptr);
}

TEST(WorldLoader, TheSampleDirectoryFollowsLxSampleDir) {
  const char* old = std::getenv("LX_SAMPLE_DIR");
  std::string saved = old ? old : "";
  setenv("LX_SAMPLE_DIR", "/some/where", 1);
  EXPECT_EQ(default_sample_dir(), std::filesystem::path("/some/where"));
  if (old)
    setenv("LX_SAMPLE_DIR", saved.c_str(), 1);
  else
    unsetenv("LX_SAMPLE_DIR");
  EXPECT_NE(default_sample_dir(), std::filesystem::path("/some/where"));
}

TEST(CellScene, TheHallHasItsLightsAndAnUnknownCellIsAnError) {
  Sample s;
  Diagnostics diag;
  BuiltScene b = build_cell_scene(s.sources(), std::string(sample::kHallName), {}, diag);
  EXPECT_TRUE(diag.errors.empty());
  EXPECT_FALSE(b.model);
  EXPECT_EQ(b.scene.lights.size(), sample::kHallLights);
  EXPECT_GT(b.scene.instances.size(), 0u);
  EXPECT_TRUE(b.build.missing_models.empty());
  EXPECT_THROW(build_cell_scene(s.sources(), "No Such Cell", {}, diag), Error);
}

TEST(CellScene, AModelFromTheArchiveAndOneThatIsNotThere) {
  Sample s;
  Diagnostics diag;
  BuiltScene b = build_model_scene(s.sources(), s.manifest.models.front(), 0, diag);
  EXPECT_TRUE(b.model);
  EXPECT_TRUE(diag.errors.empty()) << diag.errors.front();
  EXPECT_GT(b.scene.instances.size(), 0u);
  Diagnostics bad;
  build_model_scene(s.sources(), "meshes\\no\\such.nif", 0, bad);
  ASSERT_EQ(bad.errors.size(), 1u);
  EXPECT_NE(bad.errors[0].find("such.nif"), std::string::npos) << bad.errors[0];
  EXPECT_THROW(build_model_scene(DataSources{}, "not/a/file.nif", 0, bad), Error);
}

TEST(SceneRenderer, BothRenderersGiveThePictureAskedFor) {
  Sample s;
  Diagnostics diag;
  BuiltScene b = build_cell_scene(s.sources(), std::string(sample::kHallName), {}, diag);
  scene::Camera cam = scene::frame_camera(b.scene, scene::View::Auto, 48.0f / 32.0f);
  EXPECT_FALSE(parse_renderer("cycles"));
  for (RendererKind kind : {RendererKind::Raster, RendererKind::Trace}) {
    trace::TraceOptions to;
    to.spp = 1;
    SceneRenderer r(kind, {}, to);
    std::vector<std::string> warnings;
    image::Image img = r.render(b.scene, cam, 48, 32, warnings);
    ASSERT_EQ(img.width, 48u);
    ASSERT_EQ(img.height, 32u);
    ASSERT_EQ(img.pixels.size(), 48u * 32u * 4u);
    size_t lit = 0;
    for (size_t i = 0; i < img.pixels.size(); i += 4) lit += img.pixels[i] + img.pixels[i + 1] + img.pixels[i + 2] > 30;
    EXPECT_GT(lit, 48u * 32u / 4) << (kind == RendererKind::Raster ? "raster" : "trace");
  }
}

}  // namespace
}  // namespace lx::engine
