#include "tes3/terrain.h"

#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/land.h"
#include "formats/esm/landtexture.h"
#include "formats/esm/plugin_writer.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

// Two exterior cells side by side. Cell (0,0): tile columns 0-7 show 'a',
// 8-14 'b', 15 'a' again; cell (1,0) is all 'b'.
class TwoCells : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_.path() / "Data");
    esm::Header h;
    h.file_type = esm::file_type::kEsm;
    esm::PluginWriter w(h);
    for (auto [id, index, file] : {std::tuple{"lx_a", 0u, "a.tga"}, std::tuple{"lx_b", 1u, "b.tga"}}) {
      esm::LandTexture t;
      t.id = id;
      t.index = index;
      t.texture = file;
      w.add(t);
    }
    for (int cx : {0, 1}) {
      esm::Land land;
      land.grid_x = cx;
      land.grid_y = 0;
      land.flags = 0;  // as OpenMW-CS writes it: the VTEX below is used all the same
      land.textures.emplace();
      for (int ty = 0; ty < 16; ++ty)
        for (int tx = 0; tx < 16; ++tx) {
          bool a = cx == 0 && (tx < 8 || tx == 15);
          (*land.textures)[ty * 16 + tx] = a ? 1 : 2;  // VTEX is INTV + 1
        }
      w.add(land);
    }
    write_file(dir_.path() / "Data/terrain.esm", w.finish());
    vfs::Config cfg;
    cfg.data_dirs = {dir_.path() / "Data"};
    cfg.content = {"terrain.esm"};
    vfs_ = std::make_unique<vfs::Vfs>(cfg);
    world_ = std::make_unique<World>(World::load(*vfs_));
    lib_ = std::make_unique<ModelLibrary>(*vfs_);
  }

  // Texture weights at vertex (x, y) of the cell's layers, undoing the
  // over-compositing: w_k = alpha_k * product over later layers of (1 - alpha_j).
  std::map<std::string, float> weights(const scene::Scene& s, int x, int y) const {
    std::map<std::string, float> w;
    float above = 1.0f;
    for (size_t i = s.instances.size(); i-- > 0;) {
      const scene::Mesh& m = s.meshes[s.instances[i].mesh];
      float alpha = m.colors[y * 65 + x].a;
      std::string name = m.name.substr(m.name.find_last_of("\\/ ") + 1);
      name = name.substr(0, name.find('.'));  // the texture's stem: "a" or "b"
      w[name] += alpha * above;
      above *= 1.0f - alpha;
    }
    return w;
  }

  scene::Scene build(int cx) {
    scene::Scene s;
    SceneModels models(s, *lib_, *vfs_);
    add_terrain(*world_, cx, 0, models, s);
    return s;
  }

  test::TempDir dir_;
  std::unique_ptr<vfs::Vfs> vfs_;
  std::unique_ptr<World> world_;
  std::unique_ptr<ModelLibrary> lib_;
};

TEST_F(TwoCells, LayersAreCoplanarOverlaysOfAnOpaqueBase) {
  scene::Scene s = build(0);
  ASSERT_EQ(s.instances.size(), 2u);
  const scene::Instance &base = s.instances[0], &over = s.instances[1];
  EXPECT_EQ(base.overlay_of, -1);
  EXPECT_EQ(over.overlay_of, 0);
  EXPECT_EQ(s.meshes[base.mesh].indices, s.meshes[over.mesh].indices);
  EXPECT_EQ(s.meshes[base.mesh].positions, s.meshes[over.mesh].positions);
  EXPECT_EQ(s.materials[base.material].alpha_mode, scene::AlphaMode::Opaque);
  const scene::Material& om = s.materials[over.material];
  EXPECT_EQ(om.alpha_mode, scene::AlphaMode::Blend);
  EXPECT_FALSE(om.depth_write);
  EXPECT_FALSE(om.sort) << "the layer order makes the weights add up";
  EXPECT_EQ(s.meshes[base.mesh].triangle_count(), 64u * 64u * 2u);
}

TEST_F(TwoCells, WeightsBlendAcrossTileEdgesAndAddUpToOne) {
  scene::Scene s = build(0);
  for (int y = 0; y < 65; y += 8)
    for (int x = 0; x < 65; ++x) {
      float sum = 0;
      for (auto [t, w] : weights(s, x, y)) sum += w;
      ASSERT_NEAR(sum, 1.0f, 1e-5f) << x << "," << y;
    }
  // Inside tiles: one texture. On the 'a' | 'b' edge between tiles 7 and 8
  // (vertex column 32): half each.
  EXPECT_NEAR(weights(s, 20, 10)["a"], 1.0f, 1e-5f);
  EXPECT_NEAR(weights(s, 36, 10)["b"], 1.0f, 1e-5f);
  EXPECT_NEAR(weights(s, 32, 10)["a"], 0.5f, 1e-5f);
  EXPECT_NEAR(weights(s, 32, 10)["b"], 0.5f, 1e-5f);
  // One quad in from the edge the blend is over.
  EXPECT_NEAR(weights(s, 33, 10)["b"], 1.0f, 1e-5f);
}

TEST_F(TwoCells, TheSeamBetweenCellsBlendsTheSameFromBothSides) {
  scene::Scene left = build(0), right = build(1);
  // Column 64 of cell (0,0) is column 0 of cell (1,0): tile 15 ('a') meets
  // the neighbour's tile 0 ('b').
  auto l = weights(left, 64, 10), r = weights(right, 0, 10);
  EXPECT_NEAR(l["a"], 0.5f, 1e-5f);
  EXPECT_NEAR(r["a"], 0.5f, 1e-5f);
  EXPECT_NEAR(r["b"], 0.5f, 1e-5f);
  // Past the seam, cell (1,0) is plain 'b'.
  EXPECT_NEAR(weights(right, 1, 10)["b"], 1.0f, 1e-5f);
}

// OpenMW-CS's LAND: DATA = 0, VHGT and VNML present. The heights are used
// (OpenMW decides by presence), not the flat default height.
TEST(Terrain, HeightsWithDataFlagsZeroAreUsed) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "Data");
  esm::PluginWriter w(esm::Header{});
  esm::Land land;
  land.grid_x = 2;
  land.grid_y = -1;
  land.flags = 0;
  std::array<float, esm::kLandVertices> world;
  for (size_t i = 0; i < esm::kLandVertices; ++i) world[i] = 256.0f + static_cast<float>(i % 65) * 8.0f;
  land.heights = esm::LandHeights::encode(world);
  land.normals.assign(esm::kLandVertices * 3, 0);
  for (size_t i = 0; i < esm::kLandVertices; ++i) land.normals[i * 3 + 2] = 127;
  w.add(land);
  write_file(dir.path() / "Data/cs.esp", w.finish());
  vfs::Config cfg;
  cfg.data_dirs = {dir.path() / "Data"};
  cfg.content = {"cs.esp"};
  vfs::Vfs vfs(cfg);
  World wd = World::load(vfs);
  ModelLibrary lib(vfs);
  scene::Scene s;
  SceneModels models(s, lib, vfs);
  TerrainStats st = add_terrain(wd, 2, -1, models, s);
  ASSERT_GE(st.meshes, 1u);
  const scene::Mesh& m = s.meshes[s.instances[0].mesh];
  ASSERT_EQ(m.positions.size(), esm::kLandVertices);
  EXPECT_FLOAT_EQ(m.positions[0].z, 256.0f);
  EXPECT_FLOAT_EQ(m.positions[64].z, 256.0f + 64 * 8.0f);
  EXPECT_FLOAT_EQ(m.positions[0].x, 2 * esm::kLandCellSize);
  EXPECT_FLOAT_EQ(m.positions[0].y, -1 * esm::kLandCellSize);
}

}  // namespace
}  // namespace lx::tes3
