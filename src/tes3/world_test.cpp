#include "tes3/world.h"

#include <gtest/gtest.h>

#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"

namespace lx::tes3 {
namespace {

esm::Object stat(std::string id, std::string model, bool deleted = false) {
  esm::Object o;
  o.type = "STAT";
  o.id = std::move(id);
  o.model = std::move(model);
  o.deleted = deleted;
  return o;
}

esm::CellRef ref(uint8_t master, uint32_t index, std::string id, float x) {
  esm::CellRef r;
  r.ref_num = {index, master};
  r.id = std::move(id);
  r.pos.pos = {x, 0, 0};
  return r;
}

esm::Cell interior(std::string name) {
  esm::Cell c;
  c.name = std::move(name);
  c.flags = esm::cell_flags::kInterior;
  return c;
}

esm::Cell exterior(int x, int y) {
  esm::Cell c;
  c.grid_x = x;
  c.grid_y = y;
  return c;
}

esm::Plugin build(std::string name, std::vector<esm::Master> masters,
                  const std::function<void(esm::PluginWriter&)>& fill) {
  esm::Header h;
  h.masters = std::move(masters);
  esm::PluginWriter w(h);
  fill(w);
  return esm::Plugin::load(MappedFile::from_bytes(w.finish(), name), CodePage::Win1252);
}

// Base.esm: two statics, a hall with three references, an exterior (0,0)
// with one. Patch.esp (master Base.esm) overrides one static, deletes the
// other, moves hall reference 2, deletes 3, adds its own reference 1, moves
// the exterior reference to (1,0), and brings a new interior.
World sample_world() {
  std::vector<esm::Plugin> ps;
  ps.push_back(build("Data/Base.esm", {}, [](esm::PluginWriter& w) {
    w.add(stat("crate", "o\\crate.nif"));
    w.add(stat("barrel", "o\\barrel.nif"));
    esm::Cell hall = interior("Lx Hall");
    hall.refs = {ref(0, 1, "crate", 1), ref(0, 2, "crate", 2), ref(0, 3, "barrel", 3)};
    w.add(hall);
    esm::Cell ext = exterior(0, 0);
    ext.refs = {ref(0, 4, "crate", 100)};
    w.add(ext);
  }));
  ps.push_back(build("Data/Patch.esp", {{"base.ESM", 0}}, [](esm::PluginWriter& w) {
    w.add(stat("crate", "o\\crate_new.nif"));
    w.add(stat("barrel", "", true));
    esm::Cell hall = interior("LX HALL");
    esm::CellRef moved = ref(1, 2, "crate", 20);
    esm::CellRef gone = ref(1, 3, "barrel", 3);
    gone.deleted = true;
    hall.refs = {moved, gone, ref(0, 1, "crate", 50)};
    w.add(hall);
    esm::Cell ext = exterior(0, 0);
    esm::CellRef mv = ref(1, 4, "crate", 9000);
    mv.moved = esm::MoveTarget{false, 1, 0, {}};
    ext.refs = {mv};
    w.add(ext);
  }));
  return World::merge(std::move(ps));
}

TEST(World, LaterRecordReplacesAndDeleteRemoves) {
  World w = sample_world();
  auto crate = w.find_object("CRATE");
  ASSERT_TRUE(crate);
  EXPECT_EQ(crate->file, 1u);
  EXPECT_EQ(w.plugins()[1].load<esm::Object>(crate->record).model, "o\\crate_new.nif");
  EXPECT_FALSE(w.find_object("barrel"));
  EXPECT_FALSE(w.find("STAT", "barrel"));
}

TEST(World, CellRefsMergeThroughTheMasterList) {
  World w = sample_world();
  EXPECT_TRUE(w.warnings().empty()) << w.warnings().front();
  const MergedCell* hall = w.interior("lx hall");
  ASSERT_NE(hall, nullptr);
  EXPECT_EQ(hall->header_file, 1u);
  ASSERT_EQ(hall->refs.size(), 3u);
  // Base's 1, Base's 2 (modified by Patch), Patch's own 1; Base's 3 deleted.
  const MergedRef& a = hall->refs.at({0, 1});
  EXPECT_FLOAT_EQ(a.ref.pos.pos[0], 1);
  const MergedRef& b = hall->refs.at({0, 2});
  EXPECT_FLOAT_EQ(b.ref.pos.pos[0], 20);
  EXPECT_EQ(b.file, 1u);
  const MergedRef& c = hall->refs.at({1, 1});
  EXPECT_FLOAT_EQ(c.ref.pos.pos[0], 50);
  EXPECT_EQ(hall->refs.count({0, 3}), 0u);
}

TEST(World, MovedReferenceShowsInTheDestinationOnly) {
  World w = sample_world();
  const MergedCell* from = w.exterior(0, 0);
  const MergedCell* to = w.exterior(1, 0);
  ASSERT_NE(from, nullptr);
  ASSERT_NE(to, nullptr);
  EXPECT_TRUE(from->refs.empty());
  ASSERT_EQ(to->refs.size(), 1u);
  EXPECT_FLOAT_EQ(to->refs.begin()->second.ref.pos.pos[0], 9000);
  EXPECT_EQ(to->refs.begin()->first, (RefKey{0, 4}));
}

TEST(World, MissingMasterIsAWarningNotAnError) {
  std::vector<esm::Plugin> ps;
  ps.push_back(build("Lonely.esp", {{"Absent.esm", 0}}, [](esm::PluginWriter& w) {
    esm::Cell c = interior("Room");
    c.refs = {ref(1, 7, "x", 0)};
    w.add(c);
  }));
  World w = World::merge(std::move(ps));
  ASSERT_EQ(w.warnings().size(), 1u);
  EXPECT_NE(w.warnings()[0].find("Absent.esm"), std::string::npos);
  ASSERT_NE(w.interior("room"), nullptr);
  EXPECT_EQ(w.interior("room")->refs.size(), 1u);
}

// OpenMW-CS numbers references per cell: the same RefNum in two cells is two
// references, and a patch that edits one leaves the other alone
// (apps/openmw/mwworld/cellstore.cpp keys references per cell).
TEST(World, RefNumReusedInTwoCellsStaysInBoth) {
  std::vector<esm::Plugin> ps;
  ps.push_back(build("Game.omwgame", {}, [](esm::PluginWriter& w) {
    w.add(stat("crate", "o\\crate.nif"));
    esm::Cell a = interior("Cellar");
    a.refs = {ref(0, 1, "crate", 1), ref(0, 2, "crate", 2)};
    w.add(a);
    esm::Cell b = interior("Attic");
    b.refs = {ref(0, 1, "crate", 10), ref(0, 2, "crate", 20), ref(0, 3, "crate", 30)};
    w.add(b);
    esm::Cell e = exterior(0, 0);
    e.refs = {ref(0, 1, "crate", 100)};
    w.add(e);
  }));
  ps.push_back(build("Patch.omwaddon", {{"Game.omwgame", 0}}, [](esm::PluginWriter& w) {
    esm::Cell a = interior("Cellar");
    a.refs = {ref(1, 1, "crate", 5)};  // edits the cellar's 1 only
    w.add(a);
  }));
  World w = World::merge(std::move(ps));
  const MergedCell* cellar = w.interior("cellar");
  const MergedCell* attic = w.interior("attic");
  const MergedCell* ext = w.exterior(0, 0);
  ASSERT_TRUE(cellar && attic && ext);
  ASSERT_EQ(cellar->refs.size(), 2u);
  ASSERT_EQ(attic->refs.size(), 3u);
  ASSERT_EQ(ext->refs.size(), 1u);
  EXPECT_FLOAT_EQ(cellar->refs.at({0, 1}).ref.pos.pos[0], 5);
  EXPECT_EQ(cellar->refs.at({0, 1}).file, 1u);
  EXPECT_FLOAT_EQ(attic->refs.at({0, 1}).ref.pos.pos[0], 10);
  EXPECT_FLOAT_EQ(ext->refs.at({0, 1}).ref.pos.pos[0], 100);
}

// A delete in a patch removes the master's reference from that cell only.
TEST(World, DeleteInAPatchRemovesFromItsCellOnly) {
  std::vector<esm::Plugin> ps;
  ps.push_back(build("Base.esm", {}, [](esm::PluginWriter& w) {
    w.add(stat("crate", "o\\crate.nif"));
    esm::Cell a = interior("A");
    a.refs = {ref(0, 7, "crate", 1)};
    w.add(a);
    esm::Cell b = interior("B");
    b.refs = {ref(0, 7, "crate", 2)};
    w.add(b);
  }));
  ps.push_back(build("Patch.esp", {{"Base.esm", 0}}, [](esm::PluginWriter& w) {
    esm::Cell b = interior("B");
    esm::CellRef gone = ref(1, 7, "crate", 2);
    gone.deleted = true;
    b.refs = {gone};
    w.add(b);
  }));
  World w = World::merge(std::move(ps));
  EXPECT_EQ(w.interior("a")->refs.size(), 1u);
  EXPECT_TRUE(w.interior("b")->refs.empty());
}

// After an MVRF, the reference lives in its destination: a later plain block
// of it in the source cell is ignored (OpenMW skips refs in the cell's moved
// list), and its leased copy wins over a destination block with the same key.
TEST(World, MoveThenLaterEditsFollowOpenMw) {
  std::vector<esm::Plugin> ps;
  ps.push_back(build("Base.esm", {}, [](esm::PluginWriter& w) {
    w.add(stat("crate", "o\\crate.nif"));
    esm::Cell from = exterior(0, 0);
    from.refs = {ref(0, 4, "crate", 100), ref(0, 5, "crate", 101)};
    w.add(from);
    esm::Cell to = exterior(1, 0);
    to.refs = {ref(0, 9, "crate", 8200)};
    w.add(to);
  }));
  ps.push_back(build("Mover.esp", {{"Base.esm", 0}}, [](esm::PluginWriter& w) {
    esm::Cell from = exterior(0, 0);
    esm::CellRef mv = ref(1, 4, "crate", 9000);
    mv.moved = esm::MoveTarget{false, 1, 0, {}};
    from.refs = {mv};
    w.add(from);
  }));
  ps.push_back(build("Late.esp", {{"Base.esm", 0}}, [](esm::PluginWriter& w) {
    esm::Cell from = exterior(0, 0);
    from.refs = {ref(1, 4, "crate", 55), ref(1, 5, "crate", 66)};  // 4 has moved away: ignored
    w.add(from);
    esm::Cell to = exterior(1, 0);
    to.refs = {ref(1, 4, "crate", 7)};  // the leased reference wins over this
    w.add(to);
  }));
  World w = World::merge(std::move(ps));
  const MergedCell* from = w.exterior(0, 0);
  const MergedCell* to = w.exterior(1, 0);
  ASSERT_TRUE(from && to);
  ASSERT_EQ(from->refs.size(), 1u);
  EXPECT_FLOAT_EQ(from->refs.at({0, 5}).ref.pos.pos[0], 66);
  ASSERT_EQ(to->refs.size(), 2u);
  EXPECT_FLOAT_EQ(to->refs.at({0, 4}).ref.pos.pos[0], 9000);
  EXPECT_EQ(to->refs.at({0, 4}).file, 1u);
  EXPECT_FLOAT_EQ(to->refs.at({0, 9}).ref.pos.pos[0], 8200);
}

// Real mods name Morrowind.esm, which is never here: its edited references
// are kept (with a warning for the master) and never collide with the
// plugin's own references of the same index.
TEST(World, MissingMasterReferencesKeepTheirOwnKeys) {
  std::vector<esm::Plugin> ps;
  ps.push_back(build("Mod.esp", {{"Morrowind.esm", 0}}, [](esm::PluginWriter& w) {
    w.add(stat("crate", "o\\crate.nif"));
    esm::Cell c = interior("Room");
    c.refs = {ref(1, 7, "crate", 1), ref(0, 7, "crate", 2)};
    w.add(c);
  }));
  World w = World::merge(std::move(ps));
  ASSERT_EQ(w.warnings().size(), 1u);
  const MergedCell* room = w.interior("room");
  ASSERT_NE(room, nullptr);
  ASSERT_EQ(room->refs.size(), 2u);
  EXPECT_FLOAT_EQ(room->refs.at({0, 7}).ref.pos.pos[0], 2);
  const MergedRef& vanilla = room->refs.at({RefKey::missing_master(0, 1), 7});
  EXPECT_TRUE(vanilla.key.from_missing_master());
  EXPECT_EQ(vanilla.key.naming_file(), 0u);
  EXPECT_EQ(vanilla.key.master(), 1);
  EXPECT_FLOAT_EQ(vanilla.ref.pos.pos[0], 1);
}

TEST(World, CellsListInteriorsFirst) {
  World w = sample_world();
  auto cells = w.cells();
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_TRUE(cells[0]->interior());
  EXPECT_EQ(cells[0]->label(), "LX HALL");
  EXPECT_EQ(cells[1]->label(), "(0,0)");
}

}  // namespace
}  // namespace lx::tes3
