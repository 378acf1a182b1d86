// The Assimp path: Collada as the Better Collada exporter writes it, placed
// as OpenMW places it (Z up, no unit scaling, Collision hidden), materials,
// the real OpenMW example-suite files, and the wire from the worker.
#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "tes3/models_assimp.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

std::span<const uint8_t> as_bytes(const std::string& s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

// One triangle (0,0,0) (10,0,0) (0,20,5), in a node with a blinn effect
// whose numbers start with blanks, as the Better Collada exporter writes them.
std::string collada(const std::string& asset, const std::string& extra_nodes = "") {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset>)" + asset + R"(</asset>
<library_effects><effect id="fx"><profile_COMMON><technique sid="common"><blinn>
  <emission><color>  0.25 0.0 0.5 1.0 </color></emission>
  <ambient><color>  0.75 0.5 0.25 1.0 </color></ambient>
  <diffuse><color>  0.5 0.25 0.125 1.0 </color></diffuse>
  <shininess><float> 79 </float></shininess>
</blinn></technique></profile_COMMON></effect></library_effects>
<library_materials><material id="mat" name="tri_material"><instance_effect url="#fx"/></material></library_materials>
<library_geometries><geometry id="tri" name="tri"><mesh>
  <source id="pos"><float_array id="pa" count="9"> 0 0 0 10 0 0 0 20 5 </float_array>
    <technique_common><accessor source="#pa" count="3" stride="3">
      <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
    </accessor></technique_common></source>
  <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
  <triangles count="1" material="m1"><input semantic="VERTEX" source="#v" offset="0"/><p> 0 1 2 </p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s" name="scene">
  <node id="n" name="tri_node"><matrix sid="transform"> 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 </matrix>
    <instance_geometry url="#tri"><bind_material><technique_common>
      <instance_material symbol="m1" target="#mat"/></technique_common></bind_material></instance_geometry></node>
)" + extra_nodes + R"(</visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)";
}

void expect_vec(const glm::vec3& got, const glm::vec3& want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 1e-4f) << what;
  EXPECT_NEAR(got.y, want.y, 1e-4f) << what;
  EXPECT_NEAR(got.z, want.z, 1e-4f) << what;
}

TEST(AssimpCollada, LeadingBlanksInNumbersLoadWithTheirColours) {
  ParsedModel m = parse_with_assimp(as_bytes(collada("<up_axis>Z_UP</up_axis>")), "meshes\\tri.dae");
  ASSERT_TRUE(m.ok()) << m.error;
  ASSERT_EQ(m.shapes.size(), 1u);
  const ModelShape& s = m.shapes[0];
  EXPECT_EQ(s.mesh.triangle_count(), 1u);
  EXPECT_EQ(s.material.name, "tri_material");
  expect_vec(s.material.diffuse, {0.5f, 0.25f, 0.125f}, "diffuse");
  expect_vec(s.material.ambient, {0.75f, 0.5f, 0.25f}, "ambient (the effect's own, as OSG's reader keeps it)");
  expect_vec(s.material.emissive, {0.25f, 0.0f, 0.5f}, "emission");
  EXPECT_TRUE(s.material.lighting);
  EXPECT_TRUE(s.texture_files[static_cast<size_t>(scene::TextureSlot::Base)].empty());
}

TEST(AssimpCollada, UpAxisTurnedAsOsgTurnsIt) {
  // Z_UP as written; Y_UP: +90 degrees about X (y -> z, z -> -y); X_UP: +90 about Y (x -> -z, z -> x).
  struct Case {
    const char* asset;
    glm::vec3 min, max;
  } cases[] = {
      {"<up_axis>Z_UP</up_axis>", {0, 0, 0}, {10, 20, 5}},
      {"<up_axis>Y_UP</up_axis>", {0, -5, 0}, {10, 0, 20}},
      {"", {0, -5, 0}, {10, 0, 20}},  // no up_axis: Y_UP, COLLADA's default (and OSG's)
      {"<up_axis>X_UP</up_axis>", {0, 0, -10}, {5, 20, 0}},
  };
  for (const Case& c : cases) {
    ParsedModel m = parse_with_assimp(as_bytes(collada(c.asset)), "tri.dae");
    ASSERT_TRUE(m.ok()) << c.asset << ": " << m.error;
    expect_vec(m.bounds.min, c.min, c.asset);
    expect_vec(m.bounds.max, c.max, c.asset);
  }
}

TEST(AssimpCollada, UnitIsNotAScale) {
  // OpenMW uses Collada coordinates as game units whatever <unit> says.
  for (const char* unit : {"<unit meter=\"1.0\" name=\"meter\"/>", "<unit meter=\"0.01\" name=\"centimeter\"/>",
                           "<unit meter=\"0\"/>", "<unit meter=\"junk\"/>"}) {
    ParsedModel m = parse_with_assimp(as_bytes(collada(std::string(unit) + "<up_axis>Z_UP</up_axis>")), "tri.dae");
    ASSERT_TRUE(m.ok()) << unit << ": " << m.error;
    expect_vec(m.bounds.max, {10, 20, 5}, unit);
  }
}

TEST(AssimpCollada, CollisionNodeIsHiddenAsOpenMWHidesIt) {
  std::string collision = R"(<node id="c" name="COLLISION"><node id="cm" name="collisionmesh">
    <matrix sid="transform">1 0 0 100 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#tri"/></node></node>
)";
  ParsedModel m = parse_with_assimp(as_bytes(collada("<up_axis>Z_UP</up_axis>", collision)), "tri.dae");
  ASSERT_TRUE(m.ok()) << m.error;
  EXPECT_EQ(m.shapes.size(), 1u);
  EXPECT_NEAR(m.bounds.max.x, 10.0f, 1e-4f);  // the copy moved by 100 is not drawn

  // A model that is nothing but collision has nothing to draw: an error naming the file.
  std::string only = collada("<up_axis>Z_UP</up_axis>");
  only.replace(only.find("name=\"tri_node\""), 15, "name=\"collision\"");
  ParsedModel none = parse_with_assimp(as_bytes(only), "meshes\\only_collision.dae");
  EXPECT_FALSE(none.ok());
  EXPECT_NE(none.error.find("meshes\\only_collision.dae: parse error: expected a Collada document"), std::string::npos)
      << none.error;
}

TEST(AssimpCollada, BrokenDocumentsAreErrorsNamingTheFile) {
  std::string cut = collada("<up_axis>Z_UP</up_axis>");
  cut.resize(cut.size() / 2);
  for (const std::string& bad : {cut, std::string("<COLLADA>"), std::string("not a model at all")}) {
    ParsedModel m = parse_with_assimp(as_bytes(bad), "meshes\\bad.dae");
    EXPECT_FALSE(m.ok());
    EXPECT_EQ(m.error.rfind("meshes\\bad.dae: parse error: ", 0), 0u) << m.error;
    EXPECT_NE(m.error.find("Collada"), std::string::npos) << m.error;
  }
}

// --- the real files of the OpenMW example suite (CC0), read in place ---

std::filesystem::path example(const std::filesystem::path& root, const char* rel) {
  return root / "mods/openmw_example_props" / rel;
}

TEST(RealCollada, BarrelIsZUpAtGameScaleWithItsMaterial) {
  LX_REQUIRE_REALDATA(root);
  auto path = example(root, "example_static_props/data/meshes/the_barrel.dae");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent; skipping";
  MappedFile f = MappedFile::open(path);
  ParsedModel m = parse_with_assimp(f.bytes(), "meshes\\the_barrel.dae");
  ASSERT_TRUE(m.ok()) << m.error;
  // The barrel only: its "collision" node (a 44-triangle hull) is hidden, as in OpenMW.
  ASSERT_EQ(m.shapes.size(), 1u);
  const ModelShape& s = m.shapes[0];
  EXPECT_EQ(s.mesh.name, "the_barrel");
  EXPECT_EQ(s.mesh.triangle_count(), 916u);
  // Z up, 1 unit = 1 game unit: standing on the floor, 78.5 units tall
  // (about 1.1 m), 62.9 across; Assimp's default would have put it Y up.
  expect_vec(m.bounds.min, {-31.4614f, -31.4614f, 0.729506f}, "barrel min");
  expect_vec(m.bounds.max, {31.4614f, 31.4614f, 79.2102f}, "barrel max");
  EXPECT_EQ(s.texture_files[static_cast<size_t>(scene::TextureSlot::Base)], "textures/the_barrel.dds");
  EXPECT_EQ(m.texture_names, std::vector<std::string>{"textures/the_barrel.dds"});
  expect_vec(s.material.diffuse, {1, 1, 1}, "diffuse (white under a diffuse texture)");
  expect_vec(s.material.ambient, {0.634393f, 0.634393f, 0.634393f}, "ambient");
  expect_vec(s.material.emissive, {0, 0, 0}, "emission");
  ASSERT_EQ(s.mesh.uvs.size(), 1u);
  ASSERT_EQ(s.mesh.normals.size(), s.mesh.positions.size());
}

TEST(RealCollada, BarrelTextureResolvesThroughTheVfs) {
  LX_REQUIRE_REALDATA(root);
  auto data = example(root, "example_static_props/data");
  if (!std::filesystem::exists(data / "meshes/the_barrel.dae")) GTEST_SKIP() << data << " absent; skipping";
  vfs::Config cfg;
  cfg.data_dirs = {data};
  vfs::Vfs v(cfg);
  ModelLibrary lib(v);
  scene::Scene sc;
  SceneModels models(sc, lib, v);
  const PlacedModel& placed = models.place("meshes\\the_barrel.dae");
  ASSERT_TRUE(placed.model && placed.model->ok()) << (placed.model ? placed.model->error : "no model");
  ASSERT_EQ(placed.parts.size(), 1u);
  int tex = sc.materials[placed.parts[0].second].slot(scene::TextureSlot::Base).texture;
  ASSERT_GE(tex, 0);
  // "textures/the_barrel.dds" is a data-folder path, as OpenMW's image callback reads it.
  EXPECT_EQ(sc.textures[tex].name, "textures\\the_barrel.dds");
  EXPECT_TRUE(models.missing_textures().empty());
  EXPECT_NE(sc.textures[tex].acquire(), nullptr);
}

TEST(RealCollada, LandRacerLoadsInBindPose) {
  LX_REQUIRE_REALDATA(root);
  auto path = example(root, "example_animated_creature/data/meshes/land_racer.dae");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent; skipping";
  MappedFile f = MappedFile::open(path);
  ParsedModel m = parse_with_assimp(f.bytes(), "meshes\\land_racer.dae");
  ASSERT_TRUE(m.ok()) << m.error;
  ASSERT_EQ(m.shapes.size(), 1u);  // collision box hidden
  EXPECT_EQ(m.shapes[0].mesh.triangle_count(), 4496u);
  expect_vec(m.bounds.min, {-36.5635f, -77.0875f, -0.5437f}, "land racer min");
  expect_vec(m.bounds.max, {36.5635f, 61.2084f, 115.9656f}, "land racer max");
  EXPECT_EQ(m.shapes[0].texture_files[static_cast<size_t>(scene::TextureSlot::Base)], "textures/land_racer.dds");
}

// --- the bytes from the worker ---

TEST(AssimpWire, RoundTripsAndRefusesDamage) {
  ParsedModel m = import_with_assimp(as_bytes(collada("<up_axis>Z_UP</up_axis>")), "tri.dae");
  ASSERT_TRUE(m.ok()) << m.error;
  std::string wire = encode_model(m);
  ParsedModel back = decode_model(wire, "tri.dae");
  ASSERT_TRUE(back.ok()) << back.error;
  ASSERT_EQ(back.shapes.size(), 1u);
  EXPECT_EQ(back.shapes[0].mesh.positions, m.shapes[0].mesh.positions);
  EXPECT_EQ(back.shapes[0].mesh.indices, m.shapes[0].mesh.indices);
  EXPECT_EQ(back.shapes[0].material.name, "tri_material");
  EXPECT_EQ(back.texture_names, m.texture_names);
  expect_vec(back.bounds.max, m.bounds.max, "bounds");

  // Every cut is refused, never read past.
  for (size_t n = 0; n < wire.size(); n += 7) {
    ParsedModel cut = decode_model(std::string_view(wire).substr(0, n), "tri.dae");
    EXPECT_FALSE(cut.ok()) << n;
    EXPECT_EQ(cut.error.rfind("tri.dae: parse error: ", 0), 0u) << cut.error;
  }
  // A vertex count of 2^32-1 with a few bytes behind it: refused before allocating.
  std::string huge = wire;
  size_t at = 4 + 4 + 4 + 4 + 3;  // magic, error "", shape count, name length, "tri"
  ASSERT_EQ(huge.substr(at - 3, 3), "tri");
  huge.replace(at, 4, "\xff\xff\xff\xff");
  EXPECT_FALSE(decode_model(huge, "tri.dae").ok());
  // An index past the vertices.
  ParsedModel pointing = m;
  pointing.shapes[0].mesh.indices[2] = 3;
  EXPECT_FALSE(decode_model(encode_model(pointing), "tri.dae").ok());
}

}  // namespace
}  // namespace lx::tes3
