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
