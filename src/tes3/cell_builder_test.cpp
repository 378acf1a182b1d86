#include "tes3/cell_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/light.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/nif/builder.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

// Column-vector rotation matrices, written out by hand.
glm::mat3 rx(float a) { return glm::transpose(glm::mat3(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a))); }
glm::mat3 ry(float a) { return glm::transpose(glm::mat3(std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a))); }
glm::mat3 rz(float a) { return glm::transpose(glm::mat3(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1)); }

TEST(ReferenceTransform, TranslateRotateXYZNegatedScale) {
  esm::Transform t;
  t.pos = {100, -50, 25};
  t.rot = {0.3f, -0.7f, 1.1f};
  glm::mat4 m = reference_transform(t, 1.5f);
  glm::mat3 r = rx(-0.3f) * ry(0.7f) * rz(-1.1f);
  glm::vec3 p(10, 20, 30);
  glm::vec3 expect = glm::vec3(100, -50, 25) + r * (1.5f * p);
  glm::vec3 got = glm::vec3(m * glm::vec4(p, 1));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expect[i], 1e-3f);
}

TEST(ReferenceTransform, PositiveZTurnsNorthTowardsEast) {
  esm::Transform t;
  t.rot = {0, 0, static_cast<float>(M_PI / 2)};
  glm::vec3 north = glm::vec3(reference_transform(t, 1.0f) * glm::vec4(0, 1, 0, 0));
  EXPECT_NEAR(north.x, 1.0f, 1e-6f);
  EXPECT_NEAR(north.y, 0.0f, 1e-6f);
}

TEST(CellSpec, ParsesGridsAndNames) {
  auto g = CellSpec::parse("-2, 3");
  ASSERT_TRUE(g.grid);
  EXPECT_EQ(g.grid->first, -2);
  EXPECT_EQ(g.grid->second, 3);
  EXPECT_FALSE(CellSpec::parse("Balmora, Guild of Mages").grid);
}

// A data folder written by the test: one NIF box on disk under a mixed-case
// name, a plugin with a static, a light and a hall referencing both and a
// missing model.
class SmallWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_.path() / "Data/Meshes/LX");
    nif::Builder b;
    auto shape = b.add_shape(b.root(), "Box", nif::make_box({10, 20, 30}));
    b.add_texture(shape, "tx_box.tga");
    write_file(dir_.path() / "Data/Meshes/LX/Box.NIF", b.write());

    esm::Header h;
    h.file_type = esm::file_type::kEsm;
    esm::PluginWriter w(h);
    esm::Object box;
    box.type = "STAT";
    box.id = "lx_box";
    box.model = "lx\\box.nif";
    w.add(box);
    esm::Object ghost = box;
    ghost.id = "lx_ghost";
    ghost.model = "lx\\nothing_here.nif";
    w.add(ghost);
    esm::Light light;
    light.id = "lx_light";
    light.radius = 256;
    light.color = 0x000080FF;  // R=255, G=128, B=0
    light.flags = esm::light_flags::kNegative;
    w.add(light);
    esm::Cell hall;
    hall.name = "Test Hall";
    hall.flags = esm::cell_flags::kInterior;
    hall.ambient = esm::CellAmbient{0x00404040, 0x00101010, 0x00202020, 0.5f};
    auto ref = [](uint32_t n, std::string id, float x) {
      esm::CellRef r;
      r.ref_num = {n, 0};
      r.id = std::move(id);
      r.pos.pos = {x, 0, 0};
      return r;
    };
    hall.refs = {ref(1, "lx_box", 0), ref(2, "lx_box", 100), ref(3, "lx_ghost", 200), ref(4, "lx_ghost", 300),
                 ref(5, "lx_light", 50), ref(6, "northmarker", 0)};
    w.add(hall);
    write_file(dir_.path() / "Data/test.esm", w.finish());

    vfs::Config cfg;
    cfg.data_dirs = {dir_.path() / "Data"};
    cfg.content = {"test.esm"};
    vfs_ = std::make_unique<vfs::Vfs>(cfg);
    world_ = std::make_unique<World>(World::load(*vfs_));
  }
  test::TempDir dir_;
  std::unique_ptr<vfs::Vfs> vfs_;
  std::unique_ptr<World> world_;
};

TEST_F(SmallWorld, BuildsInstancesLightsAndReportsMissingOnce) {
  ASSERT_TRUE(world_->errors().empty()) << world_->errors().front();
  ModelLibrary lib(*vfs_);
  BuildReport report;
  scene::Scene s = build_cell(*world_, *vfs_, lib, CellSpec::parse("test hall"), {}, report);
  EXPECT_EQ(s.name, "Test Hall");
  // Two boxes share one mesh (model parsed once, found through a mixed-case file name).
  EXPECT_EQ(lib.parsed(), 2u);
  size_t boxes = 0, placeholders = 0;
  for (const auto& i : s.instances) (i.placeholder ? placeholders : boxes)++;
  EXPECT_EQ(boxes, 2u);
  EXPECT_EQ(placeholders, 2u);
  EXPECT_EQ(s.instances[0].mesh, s.instances[1].mesh);
  ASSERT_EQ(report.missing_models.size(), 1u);
  EXPECT_EQ(report.missing_models[0].path, "meshes\\lx\\nothing_here.nif");
  EXPECT_EQ(report.missing_models[0].references, 2u);
  EXPECT_EQ(report.missing_models[0].cell, "Test Hall");
  EXPECT_EQ(report.skipped, 1u);  // the north marker
  // The box's texture does not exist either: reported with its use count.
  ASSERT_EQ(report.missing_textures.size(), 1u);
  EXPECT_EQ(report.missing_textures.begin()->second, 2u);

  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_FLOAT_EQ(s.lights[0].radius, 256.0f);
  EXPECT_FLOAT_EQ(s.lights[0].color.r, 1.0f);
  EXPECT_NEAR(s.lights[0].color.g, 128 / 255.0f, 1e-6f);
  EXPECT_TRUE(s.lights[0].flags.negative);
  EXPECT_FLOAT_EQ(s.lights[0].position.x, 50.0f);
  EXPECT_NEAR(s.environment.ambient.r, 64 / 255.0f, 1e-6f);
  EXPECT_TRUE(s.environment.fog);
  EXPECT_FLOAT_EQ(s.environment.fog_start, 7168.0f * 0.5f);

  // The box: 20 x 40 x 60 units, placed at x = 100.
  scene::Bounds bb = s.meshes[s.instances[1].mesh].bounds.transformed(s.instances[1].transform);
  EXPECT_NEAR(bb.min.x, 90.0f, 1e-3f);
  EXPECT_NEAR(bb.max.z, 30.0f, 1e-3f);
}

TEST_F(SmallWorld, UnknownCellIsAnError) {
  ModelLibrary lib(*vfs_);
  BuildReport report;
  EXPECT_THROW(build_cell(*world_, *vfs_, lib, CellSpec::parse("Nowhere"), {}, report), Error);
}

TEST(Assimp, LoadsObjAndColladaFromMemory) {
  std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "f 1/1 2/2 3/3 4/4\n";
  ParsedModel m = parse_with_assimp({reinterpret_cast<const uint8_t*>(obj.data()), obj.size()}, "quad.obj");
  ASSERT_TRUE(m.ok()) << m.error;
  ASSERT_EQ(m.shapes.size(), 1u);
  EXPECT_EQ(m.shapes[0].mesh.triangle_count(), 2u);
  ASSERT_EQ(m.shapes[0].mesh.uvs.size(), 1u);

  std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="pos"><float_array id="pa" count="9">0 0 0 10 0 0 0 10 5</float_array>
        <technique_common><accessor source="#pa" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#tri"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)";
  ParsedModel d = parse_with_assimp({reinterpret_cast<const uint8_t*>(dae.data()), dae.size()}, "tri.dae");
  ASSERT_TRUE(d.ok()) << d.error;
  ASSERT_EQ(d.shapes.size(), 1u);
  EXPECT_EQ(d.shapes[0].mesh.triangle_count(), 1u);
  EXPECT_NEAR(d.bounds.extent().x, 10.0f, 1e-4f);

  std::string junk = "not a model";
  EXPECT_FALSE(parse_with_assimp({reinterpret_cast<const uint8_t*>(junk.data()), junk.size()}, "x.obj").ok());
}

}  // namespace
}  // namespace lx::tes3
