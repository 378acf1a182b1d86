// The content doctor on a synthetic load order (each kind of problem once)
// and on real mods: OAAB's Construction Set plugins, held to the figures an
// independent scanner found (realdata mods/EXPECTED_mods.json).
#include "tes3/content_check.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

#include "core/mapped_file.h"
#include "core/strings.h"
#include "core/test_support.h"
#include "formats/esm/land.h"
#include "formats/esm/landtexture.h"
#include "formats/esm/light.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/nif/builder.h"
#include "tes3/cell_builder.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

TEST(ContentCheck, ReportsEachKindOfProblem) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "Data/meshes");
  std::filesystem::create_directories(dir.path() / "Data/textures");
  nif::Builder b;
  auto shape = b.add_shape(b.root(), "Box", nif::make_box({10, 10, 10}));
  b.add_texture(shape, "here.tga");
  std::vector<uint8_t> good = b.write();
  write_file(dir.path() / "Data/meshes/Good.NIF", good);
  write_file(dir.path() / "Data/meshes/cut.nif", std::vector<uint8_t>(good.begin(), good.begin() + good.size() / 2));
  write_file(dir.path() / "Data/textures/here.dds", std::vector<uint8_t>(16, 0));
  nif::Builder b2;
  auto s2 = b2.add_shape(b2.root(), "Box", nif::make_box({5, 5, 5}));
  b2.add_texture(s2, "textures\\gone.tga");
  write_file(dir.path() / "Data/meshes/notex.nif", b2.write());

  esm::Header h;
  h.masters = {{"Morrowind.esm", 79837557}};
  esm::PluginWriter w(h);
  for (auto [id, model] : {std::pair{"good", "good.nif"}, std::pair{"cut", "cut.nif"}, std::pair{"absent", "x\\absent.nif"},
                           std::pair{"notex", "NoTex.nif"}}) {
    esm::Object o;
    o.type = "STAT";
    o.id = id;
    o.model = model;
    w.add(o);
  }
  esm::Light lamp;
  lamp.id = "lamp";
  w.add(lamp);  // a light without a model
  esm::Cell c;
  c.name = "Clinic";
  c.flags = esm::cell_flags::kInterior;
  uint32_t n = 0;
  for (const char* id : {"good", "good", "cut", "absent", "notex", "lamp", "in_vanilla", "IN_VANILLA"}) {
    esm::CellRef r;
    r.ref_num = {++n, 0};
    r.id = id;
    c.refs.push_back(r);
  }
  w.add(c);
  esm::Cell fine;
  fine.name = "Fine";
  fine.flags = esm::cell_flags::kInterior;
  fine.refs = {c.refs[0]};
  w.add(fine);
  write_file(dir.path() / "Data/mod.esp", w.finish());

  vfs::Config cfg;
  cfg.data_dirs = {dir.path() / "Data"};
  cfg.content = {"mod.esp"};
  vfs::Vfs v(cfg);
  World world = World::load(v);
  ModelLibrary lib(v);
  CheckOptions two;
  two.threads = 2;
  ContentCheck check = check_content(world, v, lib, {}, two);
  ASSERT_EQ(check.cells.size(), 2u);
  ASSERT_EQ(check.warnings.size(), 1u);
  EXPECT_NE(check.warnings[0].find("Morrowind.esm"), std::string::npos);
  EXPECT_FALSE(check.clean());

  const CellCheck& cc = check.cells[0];
  EXPECT_EQ(cc.label, "Clinic");
  EXPECT_EQ(cc.references, 8u);
  EXPECT_EQ(cc.resolved, 6u);
  EXPECT_EQ(cc.lights, 1u);
  EXPECT_EQ(cc.lights_without_model, 1u);
  ASSERT_EQ(cc.unresolved_ids.size(), 1u);
  EXPECT_EQ(cc.unresolved_ids.at("in_vanilla"), 2u);
  ASSERT_EQ(cc.models.size(), 4u);
  std::map<std::string, ModelCheck> models;
  for (const ModelCheck& m : cc.models) models[m.path] = m;
  EXPECT_TRUE(models.at("meshes\\good.nif").ok());
  EXPECT_EQ(models.at("meshes\\good.nif").references, 2u);
  EXPECT_FALSE(models.at("meshes\\x\\absent.nif").present);
  EXPECT_TRUE(models.at("meshes\\cut.nif").present);
  EXPECT_NE(models.at("meshes\\cut.nif").error.find("cut.nif"), std::string::npos) << models.at("meshes\\cut.nif").error;
  EXPECT_EQ(cc.models_missing(), 1u);
  EXPECT_EQ(cc.models_broken(), 1u);
  ASSERT_EQ(cc.textures.size(), 2u);
  EXPECT_EQ(cc.textures[0].name, "here.tga");
  EXPECT_EQ(cc.textures[0].resolved, "textures\\here.dds");
  EXPECT_EQ(cc.textures[1].name, "textures\\gone.tga");
  EXPECT_FALSE(cc.textures[1].resolved);
  EXPECT_EQ(cc.textures_missing(), 1u);
  EXPECT_FALSE(cc.clean());
  EXPECT_TRUE(check.cells[1].clean());
}

// The terrain's VTEX indices go through its file's LTEX records: an index
// no LTEX defines, and an LTEX whose file is absent, are reported.
TEST(ContentCheck, TerrainTexturesResolveThroughTheirFilesLtex) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "Data/textures");
  write_file(dir.path() / "Data/textures/grass.dds", std::vector<uint8_t>(16, 0));
  write_file(dir.path() / "Data/textures/_land_default.dds", std::vector<uint8_t>(16, 0));
  esm::PluginWriter w(esm::Header{});
  for (auto [id, index, file] : {std::tuple{"grass", 0u, "grass.tga"}, std::tuple{"rock", 1u, "rock.tga"}}) {
    esm::LandTexture t;
    t.id = id;
    t.index = index;
    t.texture = file;
    w.add(t);
  }
  esm::Cell ext;
  ext.grid_x = 3;
  ext.grid_y = 4;
  w.add(ext);
  esm::Land land;
  land.grid_x = 3;
  land.grid_y = 4;
  land.textures.emplace();
  for (size_t i = 0; i < esm::kLandTextures; ++i) (*land.textures)[i] = i < 100 ? 1 : i < 200 ? 2 : i < 250 ? 9 : 0;
  w.add(land);
  write_file(dir.path() / "Data/land.esp", w.finish());
  vfs::Config cfg;
  cfg.data_dirs = {dir.path() / "Data"};
  cfg.content = {"land.esp"};
  vfs::Vfs v(cfg);
  World world = World::load(v);
  ModelLibrary lib(v);
  ContentCheck check = check_content(world, v, lib);
  ASSERT_EQ(check.cells.size(), 1u);
  const CellCheck& c = check.cells[0];
  EXPECT_TRUE(c.land);
  ASSERT_EQ(c.terrain.size(), 4u);  // indices 0, 1, 2, 9
  EXPECT_EQ(c.terrain[0].index, 0u);
  EXPECT_EQ(c.terrain[0].tiles, 6u);
  EXPECT_TRUE(c.terrain[0].resolved);
  EXPECT_EQ(c.terrain[1].name, "grass.tga");
  EXPECT_EQ(c.terrain[1].resolved, "textures\\grass.dds");
  EXPECT_EQ(c.terrain[1].tiles, 100u);
  EXPECT_EQ(c.terrain[2].name, "rock.tga");
  EXPECT_FALSE(c.terrain[2].resolved);
  EXPECT_TRUE(c.terrain[3].unknown_index);
  EXPECT_EQ(c.terrain[3].tiles, 50u);
  EXPECT_EQ(c.terrain_problems(), 2u);
  EXPECT_FALSE(check.clean());
}

// ---- real mods ----

std::filesystem::path oaab_data(const std::filesystem::path& root) { return root / "mods/oaab/Data Files"; }

struct Oaab {
  std::unique_ptr<vfs::Vfs> vfs;
  std::unique_ptr<World> world;
  std::unique_ptr<ModelLibrary> models;
};

Oaab load_oaab(const std::filesystem::path& root) {
  vfs::Config cfg;
  cfg.data_dirs = {oaab_data(root)};
  cfg.content = {"OAAB_Data.esm", "OAAB_Cells.ESP"};
  Oaab o;
  o.vfs = std::make_unique<vfs::Vfs>(cfg);
  o.world = std::make_unique<World>(World::load(*o.vfs));
  o.models = std::make_unique<ModelLibrary>(*o.vfs);
  return o;
}

nlohmann::json expected_mods(const std::filesystem::path& root) {
  std::ifstream in(root / "mods/EXPECTED_mods.json");
  return nlohmann::json::parse(in);
}

// The scanner writes paths with '/'; ours are normalised with '\'.
std::string norm(const std::string& p) { return normalize_path(p); }

TEST(ContentCheckRealMods, OaabCellsResolveAsTheIndependentScannerFound) {
  LX_REQUIRE_REALDATA(root);
  nlohmann::json expected = expected_mods(root)["oaab"];
  Oaab o = load_oaab(root);
  EXPECT_TRUE(o.world->errors().empty()) << o.world->errors().front();
  // Morrowind, Tribunal and Bloodmoon are absent, and OAAB_Cells.ESP was saved
  // against another OAAB_Data.esm: warnings, not failures.
  std::string warnings;
  for (const auto& w : o.world->warnings()) warnings += w + "\n";
  for (const auto& m : expected["masters_absent"]) EXPECT_NE(warnings.find(m.get<std::string>()), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("1713609"), std::string::npos) << warnings;

  std::vector<const MergedCell*> cells;
  for (const auto& [name, e] : expected["cells"].items()) {
    const MergedCell* c = o.world->interior(name);
    ASSERT_NE(c, nullptr) << name;
    cells.push_back(c);
  }
  ContentCheck check = check_content(*o.world, *o.vfs, *o.models, cells);
  ASSERT_EQ(check.cells.size(), cells.size());
  for (const CellCheck& cc : check.cells) {
    SCOPED_TRACE(cc.label);
    const nlohmann::json& e = expected["cells"][cc.label];
    EXPECT_EQ(cc.references, e["refs"].get<size_t>());
    EXPECT_EQ(cc.resolved, e["refs_resolved"].get<size_t>());
    EXPECT_EQ(cc.lights, e["refs_LIGH"].get<size_t>());
    EXPECT_EQ(cc.lights_without_model, e["refs_LIGH_without_model"].get<size_t>());
    std::map<std::string, size_t> unresolved;
    for (const auto& [id, n] : e["unresolved_ids"].items()) unresolved[to_lower(id)] = n.get<size_t>();
    EXPECT_EQ(cc.unresolved_ids, unresolved);

    std::map<std::string, std::pair<bool, size_t>> want_models, got_models;
    for (const auto& m : e["models"]) want_models[norm(m["path"])] = {m["present"].get<bool>(), m["refs"].get<size_t>()};
    for (const ModelCheck& m : cc.models) {
      got_models[m.path] = {m.present, m.references};
      EXPECT_TRUE(m.error.empty()) << m.path << ": " << m.error;  // every real model present parses
    }
    EXPECT_EQ(got_models, want_models);

    std::map<std::string, std::pair<bool, size_t>> want_tex, got_tex;
    for (const auto& t : e["textures"])
      want_tex[norm(t["name"])] = {t["present"].get<bool>(), t["named_by_models"].get<size_t>()};
    for (const TextureCheck& t : cc.textures) got_tex[t.name] = {t.resolved.has_value(), t.models};
    EXPECT_EQ(got_tex, want_tex);
    std::set<std::string> files, present;
    for (const TextureCheck& t : cc.textures) {
      std::string f = t.resolved ? *t.resolved : vfs::Vfs::texture_candidates(t.name).front();
      files.insert(f);
      if (t.resolved) present.insert(f);
    }
    EXPECT_EQ(files.size(), e["texture_files_distinct"].get<size_t>());
    EXPECT_EQ(present.size(), e["texture_files_present"].get<size_t>());
  }
}

// Every cell of the two plugins, not only the five the corpus documents:
// each checks without an error, and every model that is present parses.
TEST(ContentCheckRealMods, EveryOaabCellChecksAndEveryPresentModelParses) {
  LX_REQUIRE_REALDATA(root);
  Oaab o = load_oaab(root);
  ContentCheck check = check_content(*o.world, *o.vfs, *o.models);
  EXPECT_EQ(check.cells.size(), o.world->cells().size());
  EXPECT_TRUE(check.errors.empty()) << check.errors.front();
  size_t models = 0;
  for (const CellCheck& cc : check.cells)
    for (const ModelCheck& m : cc.models) {
      ++models;
      EXPECT_TRUE(!m.present || m.error.empty()) << cc.label << ": " << m.path << ": " << m.error;
    }
  EXPECT_GT(models, 600u);
}

}  // namespace
}  // namespace lx::tes3

namespace lx::tes3 {
namespace {

// The OpenMW example suite (OpenMW-CS files): template.omwgame's island at
// (0,0) with landracer.omwaddon's six Collada creatures placed on it and
// its changes to the master's references (five deleted), and the terrain
// from a LAND whose DATA flags are 0.
TEST(ContentCheckRealMods, TheExampleSuiteIslandHasItsCreaturesAndTerrain) {
  LX_REQUIRE_REALDATA(root);
  nlohmann::json addon = expected_mods(root)["openmw_example_props"]["files"]
                                        ["openmw_example_props/example_animated_creature/data/landracer.omwaddon"];
  size_t live = 0, named_landracer = 0;
  for (const auto& r : addon["cells"][0]["refs"])
    if (!r["deleted"].get<bool>()) {
      ++live;
      named_landracer += iequals(r["id"].get<std::string>(), "LandRacer");
    }
  vfs::Config cfg;
  cfg.data_dirs = {root / "esm/openmw_example_suite", root / "mods/openmw_example_props/example_animated_creature/data"};
  cfg.content = {"template.omwgame", "landracer.omwaddon"};
  vfs::Vfs v(cfg);
  World world = World::load(v);
  ModelLibrary lib(v);
  const MergedCell* island = world.exterior(0, 0);
  ASSERT_NE(island, nullptr);
  ContentCheck check = check_content(world, v, lib, {island});
  const CellCheck& c = check.cells.at(0);
  EXPECT_EQ(c.references, live);
  EXPECT_EQ(c.resolved, named_landracer);
  ASSERT_EQ(c.models.size(), 1u);
  EXPECT_EQ(c.models[0].path, "meshes\\land_racer.dae");
  EXPECT_TRUE(c.models[0].ok()) << c.models[0].error;
  EXPECT_EQ(c.models[0].references, named_landracer);
  ASSERT_EQ(c.textures.size(), 1u);
  EXPECT_TRUE(c.textures[0].resolved) << c.textures[0].name;
  EXPECT_TRUE(c.land);  // DATA = 0, VTEX present

  BuildReport report;
  scene::Scene s = build_cell(world, v, lib, CellSpec::parse("0,0"), {}, report);
  EXPECT_EQ(report.references, named_landracer);
  EXPECT_TRUE(report.missing_models.empty());
  size_t racers = 0;
  for (const auto& i : s.instances) racers += iequals(i.source, "LandRacer") && !i.placeholder;
  EXPECT_EQ(racers, named_landracer);
  // The terrain is the island, not the flat default plane.
  EXPECT_GT(s.bounds().max.z, 500.0f);
}

// Every cell of both OAAB plugins builds; what the build could not place
// is what the check reports, and every reference is placed or skipped.
TEST(ContentCheckRealMods, EveryOaabCellBuildsWithWhatTheCheckFinds) {
  LX_REQUIRE_REALDATA(root);
  Oaab o = load_oaab(root);
  ContentCheck check = check_content(*o.world, *o.vfs, *o.models);
  for (size_t i = 0; i < check.cells.size(); ++i) {
    const CellCheck& cc = check.cells[i];
    SCOPED_TRACE(cc.label);
    BuildReport report;
    scene::Scene s = build_cell(*o.world, *o.vfs, *o.models, CellSpec::parse(cc.label), {}, report);
    EXPECT_EQ(report.references + report.skipped, cc.references);
    // What the build dropped, lx scene --json says: every unresolved ID but
    // the markers the game never draws (which the build skips unread).
    std::map<std::string, size_t> unresolved = cc.unresolved_ids;
    for (const char* marker : {"prisonmarker", "divinemarker", "templemarker", "northmarker"}) unresolved.erase(marker);
    EXPECT_EQ(report.unresolved_ids, unresolved);
    std::set<std::string> built_missing, checked_missing;
    for (const auto& m : report.missing_models) built_missing.insert(m.path);
    for (const auto& m : cc.models)
      if (!m.ok()) checked_missing.insert(m.path);
    // A present model with nothing to draw (markers made of collision or
    // empty nodes alone) is placed as nothing, not as missing.
    EXPECT_EQ(built_missing, checked_missing);
    // Every placed reference gives an instance, but those whose model has
    // nothing to draw.
    size_t nothing_to_draw = 0;
    for (const auto& m : cc.models)
      if (m.ok() && o.models->get(m.path)->shapes.empty()) nothing_to_draw += m.references;
    EXPECT_GE(s.instances.size() + nothing_to_draw, report.references - cc.lights_without_model);
  }
}

}  // namespace
}  // namespace lx::tes3
