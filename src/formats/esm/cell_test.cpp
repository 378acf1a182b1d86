// CELL and its references: real cells from all_types.esp and template.omwgame,
// then cells built in code and written both ways.
#include <gtest/gtest.h>

#include <bit>

#include "core/test_support.h"
#include "formats/esm/cell.h"
#include "formats/esm/esm_test_util.h"
#include "formats/esm/plugin.h"

namespace lx::esm {
namespace {

std::vector<std::string> tags_of(const RecordView& r) {
  std::vector<std::string> out;
  for (const Subrecord& s : r.subrecords()) out.push_back(s.tag.str());
  return out;
}

// save() into a buffer, then read back what was written.
Cell round_trip(const Cell& c, std::vector<uint8_t>& buf, RefOrder order = RefOrder::kConstructionSet) {
  buf.clear();
  RecordWriter w(buf);
  c.save(w, order);
  return Cell::load(parse_record(buf));
}

TEST(EsmRefNum, PacksMasterAndIndex) {
  RefNum r = RefNum::unpack(0x020066BF);
  EXPECT_EQ(r.master, 2);
  EXPECT_EQ(r.index, 0x66BFu);
  EXPECT_EQ(r.pack(), 0x020066BFu);
  EXPECT_EQ((RefNum{0xFFFFFF, 0xFF}).pack(), 0xFFFFFFFFu);
  EXPECT_EQ((RefNum{1, 0}).pack(), 1u);
  EXPECT_THROW((RefNum{0x1000000, 0}).pack(), RefusedError);
  EXPECT_TRUE((RefNum{5, 0}).is_local(3));
  EXPECT_FALSE((RefNum{5, 3}).is_local(3));
  EXPECT_TRUE((RefNum{5, 4}).is_local(3));  // past the MAST list: OpenMW treats it as new
  EXPECT_LT((RefNum{9, 1}), (RefNum{1, 2}));  // master first, then index
}

TEST(EsmCell, RealInteriorWithEveryReferenceField) {
  LX_REQUIRE_REALDATA(root);
  Plugin p = Plugin::open(root / "esm/greatness7_tes3/all_types.esp");
  Cell c = p.load<Cell>(*p.find("CELL", "test_interior"));
  EXPECT_EQ(c.name, "test_interior");
  EXPECT_TRUE(c.interior());
  EXPECT_EQ(c.water_height, 0.0f);
  EXPECT_FALSE(c.water_height_as_int);
  ASSERT_TRUE(c.ambient);
  EXPECT_EQ(c.ambient->ambient, 0x00474747u);
  EXPECT_EQ(c.ambient->sunlight, 0x00D9D9F2u);
  EXPECT_EQ(c.ambient->fog, 0u);
  EXPECT_EQ(c.ambient->fog_density, 1.0f);
  ASSERT_EQ(c.refs.size(), 39u);
  EXPECT_EQ(c.temporary_count, 20u);
  size_t persistent = 0;
  for (const CellRef& r : c.refs) persistent += r.persistent;
  EXPECT_EQ(persistent, 19u);
  EXPECT_TRUE(c.refs[18].persistent);
  EXPECT_FALSE(c.refs[19].persistent);

  const CellRef& door = c.refs[3];
  EXPECT_EQ(door.ref_num, (RefNum{5, 0}));
  EXPECT_EQ(door.id, "test_door");
  EXPECT_EQ(door.blocked, 0);
  EXPECT_EQ(door.scale, 2.0f);
  EXPECT_EQ(door.faction, "test_faction");
  EXPECT_EQ(door.faction_rank, 2);
  EXPECT_EQ(door.health, 0);
  ASSERT_TRUE(door.door_dest);
  EXPECT_EQ(door.door_dest->pos, (std::array<float, 3>{-118784.0f, -62016.0f, 448.0f}));
  EXPECT_EQ(door.door_dest_cell, "");
  EXPECT_EQ(door.lock_level, 100);
  EXPECT_EQ(door.key, "test_misc");
  EXPECT_EQ(door.trap, "weakening touch");
  EXPECT_EQ(door.pos.pos, (std::array<float, 3>{-352.0f, 288.0f, 0.0f}));
  EXPECT_FALSE(door.deleted);
  EXPECT_EQ(c.refs[4].door_dest_cell, "Seyda Neen, Fargoth's House");

  auto by_id = [&](std::string_view id) -> const CellRef& {
    for (const CellRef& r : c.refs)
      if (r.id == id && !r.persistent) return r;
    throw std::runtime_error("no ref " + std::string(id));
  };
  EXPECT_EQ(by_id("Misc_SoulGem_Petty").soul, "test_creature");
  EXPECT_EQ(by_id("test_armor").charge, 10.0f);
  EXPECT_EQ(by_id("test_repair").owner, "test_npc");
  EXPECT_EQ(by_id("test_repair").global, "test_global_l");
  EXPECT_EQ(by_id("test_light").light_time(), 3.0f);  // a light's INTV is a float
  EXPECT_FALSE(by_id("test_static").scale == std::nullopt);
}

TEST(EsmCell, RealCellsWithNam0FirstAndMasterReferences) {
  LX_REQUIRE_REALDATA(root);
  Plugin p = Plugin::open(root / "esm/greatness7_tes3/all_types.esp");
  Cell c = p.load<Cell>(*p.find("CELL", "Dagoth Ur, Facility Cavern"));
  ASSERT_EQ(c.refs.size(), 3u);
  EXPECT_EQ(c.temporary_count, 3u);
  for (const CellRef& r : c.refs) EXPECT_FALSE(r.persistent);
  EXPECT_EQ(c.refs[0].ref_num, (RefNum{0x66BF, 2}));  // Tribunal.esm's reference
  EXPECT_EQ(c.refs[1].ref_num, (RefNum{0x7859, 3}));  // Bloodmoon.esm's
  EXPECT_EQ(c.refs[2].ref_num, (RefNum{1, 0}));       // this file's own
  EXPECT_EQ(c.refs[1].pos.pos[2], 128.0f);
  EXPECT_EQ(c.refs[2].scale, std::nullopt);
  EXPECT_EQ(c.refs[2].effective_scale(), 1.0f);

  Cell ext = p.load<Cell>(*p.find("CELL", "test_exterior"));
  EXPECT_TRUE(ext.exterior());
  EXPECT_EQ(ext.flags, cell_flags::kHasWater);
  EXPECT_EQ(ext.grid_x, -15);
  EXPECT_EQ(ext.grid_y, -8);
  EXPECT_EQ(ext.region, "Bitter Coast Region");
  EXPECT_TRUE(ext.refs.empty());

  Plugin t = Plugin::open(root / "esm/openmw_example_suite/template.omwgame");
  std::optional<Cell> island;
  t.for_each("CELL", [&](const RecordView& r) { island = t.load<Cell>(r); });
  ASSERT_TRUE(island);
  EXPECT_EQ(island->name, "");
  EXPECT_EQ(island->grid_x, 0);
  EXPECT_EQ(island->region, "Island");
}

Cell full_cell() {
  Cell c;
  c.name = "Balmora, Guild of Mages";
  c.flags = cell_flags::kInterior | cell_flags::kHasWater;
  c.grid_x = 3;
  c.grid_y = -2;
  c.region = "West Gash Region";
  c.map_color = 0x00102030;
  c.water_height = -12.5f;
  c.ambient = CellAmbient{0x00112233, 0x00445566, 0x00778899, 0.75f};

  CellRef a;
  a.ref_num = {1, 0};
  a.id = "furn_de_chair_01";
  a.blocked = 0;
  a.scale = 1.5f;
  a.owner = "ranis athrys";
  a.global = "gv_owned";
  a.faction = "Mages Guild";
  a.faction_rank = 3;
  a.soul = "dremora";
  a.charge = 42.5f;
  a.health = 7;
  a.count = 12;
  a.door_dest = Transform{{1, 2, 3}, {0.1f, 0.2f, 0.3f}};
  a.door_dest_cell = "Balmora, Caius Cosades' House";
  a.lock_level = 50;
  a.key = "key_caius_cosades";
  a.trap = "trap_fire00";
  a.pos = Transform{{10, 20, 30}, {0, 0, 1.5f}};
  a.persistent = true;
  c.refs.push_back(a);

  CellRef moved;  // a Morrowind.esm reference this plugin moved outside
  moved.ref_num = {0x1234, 1};
  moved.id = "ex_rock_01";
  moved.pos = Transform{{8192 * 5 + 100, -300, 7}, {}};
  moved.moved = MoveTarget{false, 5, -1, ""};
  c.refs.push_back(moved);

  CellRef to_interior;
  to_interior.ref_num = {0x99, 1};
  to_interior.id = "crate_01";
  to_interior.moved = MoveTarget{true, 0, 0, "Vivec, Arena"};
  c.refs.push_back(to_interior);

  CellRef gone;
  gone.ref_num = {77, 1};
  gone.id = "ex_rock_02";
  gone.deleted = true;
  gone.pos = Transform{{5, 5, 5}, {}};
  c.refs.push_back(gone);

  c.unresolved_moves.push_back({RefNum{55, 1}, MoveTarget{false, -3, 4, ""}});
  c.temporary_count = 3;
  return c;
}

TEST(EsmCell, BuiltCellRoundTrips) {
  Cell c = full_cell();
  std::vector<uint8_t> buf;
  Cell back = round_trip(c, buf);
  EXPECT_EQ(back, c);

  RecordView r = parse_record(buf);
  std::vector<std::string> want = {
      "NAME", "DATA", "RGNN", "NAM5", "WHGT", "AMBI",
      // the persistent reference, every field in the CS order
      "FRMR", "NAME", "UNAM", "XSCL", "ANAM", "BNAM", "CNAM", "INDX", "XSOL", "XCHG", "INTV", "NAM9", "DODT",
      "DNAM", "FLTV", "KNAM", "TNAM", "DATA",
      // the temporaries after NAM0; moves right before their FRMR
      "NAM0", "MVRF", "CNDT", "FRMR", "NAME", "DATA", "MVRF", "CNAM", "FRMR", "NAME", "DATA", "FRMR", "NAME",
      "DELE", "DATA",
      // the move of a reference not in this cell
      "MVRF", "CNDT"};
  EXPECT_EQ(tags_of(r), want);
  EXPECT_EQ(r.id(), "Balmora, Guild of Mages");
}

TEST(EsmCell, DeletedReferenceInBothOrders) {
  Cell c = full_cell();
  std::vector<uint8_t> buf;
  Cell omw = round_trip(c, buf, RefOrder::kOpenMw);
  std::vector<std::string> tags = tags_of(parse_record(buf));
  // OpenMW: FRMR NAME DELE and nothing more of that reference.
  auto it = std::find(tags.begin(), tags.end(), "DELE");
  ASSERT_NE(it, tags.end());
  EXPECT_EQ(*(it - 1), "NAME");
  EXPECT_EQ(*(it - 2), "FRMR");
  EXPECT_EQ(*(it + 1), "MVRF");
  ASSERT_EQ(omw.refs.size(), 4u);
  EXPECT_TRUE(omw.refs[3].deleted);
  EXPECT_EQ(omw.refs[3].id, "ex_rock_02");
  EXPECT_EQ(omw.refs[3].pos, Transform{});  // OpenMW drops DATA

  // The CS order keeps DATA after DELE.
  Cell cs = round_trip(c, buf, RefOrder::kConstructionSet);
  EXPECT_TRUE(cs.refs[3].deleted);
  EXPECT_EQ(cs.refs[3].pos.pos[0], 5.0f);
  // Either way the reference after it is read whole.
  EXPECT_EQ(omw.refs[0], cs.refs[0]);
}

TEST(EsmCell, DeletedCellVersusDeletedReference) {
  Cell c = full_cell();  // holds a deleted reference
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  c.save(w);
  EXPECT_FALSE(parse_record(buf).deleted());
  c.deleted = true;
  buf.clear();
  c.save(w);
  EXPECT_TRUE(parse_record(buf).deleted());
  EXPECT_TRUE(Cell::load(parse_record(buf)).deleted);
}

TEST(EsmCell, MovedReferences) {
  Cell c = full_cell();
  std::vector<uint8_t> buf;
  Cell back = round_trip(c, buf);
  ASSERT_TRUE(back.refs[1].moved);
  EXPECT_FALSE(back.refs[1].moved->interior);
  EXPECT_EQ(back.refs[1].moved->grid_x, 5);
  EXPECT_EQ(back.refs[1].moved->grid_y, -1);
  EXPECT_EQ(back.refs[1].ref_num, (RefNum{0x1234, 1}));
  ASSERT_TRUE(back.refs[2].moved);
  EXPECT_TRUE(back.refs[2].moved->interior);
  EXPECT_EQ(back.refs[2].moved->cell, "Vivec, Arena");
  EXPECT_FALSE(back.refs[0].moved);
  ASSERT_EQ(back.unresolved_moves.size(), 1u);
  EXPECT_EQ(back.unresolved_moves[0].target.grid_y, 4);
  // MVRF with its CNAM must not become the owner faction of a reference.
  EXPECT_EQ(back.refs[2].faction, "");
}

TEST(EsmCell, MoveFoundWhereverItsReferenceIs) {
  // A move written after its reference (order is free for MVRF in tes3).
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  w.begin("CELL");
  w.zstring("NAME", "");
  w.begin_sub("DATA");
  w.bytes().u32(0);
  w.bytes().i32(1);
  w.bytes().i32(1);
  w.end_sub();
  w.u32("FRMR", (RefNum{7, 1}).pack());
  w.zstring("NAME", "flora_01");
  w.raw("DATA", std::vector<uint8_t>(24, 0));
  w.u32("MVRF", (RefNum{7, 1}).pack());
  w.raw("CNDT", std::vector<uint8_t>{2, 0, 0, 0, 3, 0, 0, 0});
  w.end();
  Cell c = Cell::load(parse_record(buf));
  ASSERT_EQ(c.refs.size(), 1u);
  ASSERT_TRUE(c.refs[0].moved);
  EXPECT_EQ(c.refs[0].moved->grid_x, 2);
  EXPECT_EQ(c.refs[0].moved->grid_y, 3);
  EXPECT_TRUE(c.unresolved_moves.empty());
  EXPECT_TRUE(c.refs[0].persistent);  // no NAM0 in this cell
}

TEST(EsmCell, OldIntegerWaterHeightPaddedAmbiAndUnknownFields) {
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  w.begin("CELL");
  w.zstring("NAME", "Old Cell");
  w.begin_sub("DATA");
  w.bytes().u32(cell_flags::kInterior);
  w.bytes().i32(0);
  w.bytes().i32(0);
  w.end_sub();
  w.i32("INTV", -40);
  w.raw("ZZZZ", std::vector<uint8_t>{1, 2, 3});  // unknown: skipped
  w.begin_sub("AMBI");
  for (int i = 0; i < 4; ++i) w.bytes().u32(0x00010203);
  w.bytes().u32(0xDEADBEEF);  // padding some editors add
  w.end_sub();
  w.u32("FRMR", 9);
  w.zstring("NAME", "chest");
  w.raw("YYYY", std::vector<uint8_t>{9});  // unknown inside a block: skipped
  w.raw("DATA", std::vector<uint8_t>(24, 0));
  w.end();
  Cell c = Cell::load(parse_record(buf));
  EXPECT_EQ(c.water_height, -40.0f);
  EXPECT_TRUE(c.water_height_as_int);
  ASSERT_TRUE(c.ambient);
  EXPECT_EQ(c.ambient->fog, 0x00010203u);
  EXPECT_EQ(c.ambient->fog_density, std::bit_cast<float>(0x00010203u));
  ASSERT_EQ(c.refs.size(), 1u);
  EXPECT_EQ(c.refs[0].id, "chest");
  // Written back as INTV, as it came.
  std::vector<uint8_t> out;
  Cell back = round_trip(c, out);
  EXPECT_EQ(back.water_height, -40.0f);
  EXPECT_TRUE(back.water_height_as_int);
  EXPECT_TRUE(parse_record(out).find("INTV").has_value());
}

TEST(EsmCell, ShortFieldNamesRecordAndSubrecord) {
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  w.begin("CELL");
  w.zstring("NAME", "Balmora, Guild of Mages");
  w.begin_sub("DATA");
  w.bytes().u32(1);
  w.bytes().i32(0);
  w.bytes().i32(0);
  w.end_sub();
  w.raw("FRMR", std::vector<uint8_t>{1, 0});  // 2 bytes where 4 belong
  w.end();
  try {
    Cell::load(parse_record(buf, 0x1A2B0));
    FAIL() << "no error";
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()), "CELL 'Balmora, Guild of Mages' at 0x1A2B0: subrecord FRMR at " +
                                         hex_offset(0x1A2B0 + 16 + 8 + 24 + 8 + 12 + 8) +
                                         ": needs 4 bytes, 2 remain");
  }
}

TEST(EsmCell, SortRefsInTes3Order) {
  Cell c;
  auto add = [&](uint32_t index, uint8_t master, bool persistent) {
    CellRef r;
    r.ref_num = {index, master};
    r.persistent = persistent;
    c.refs.push_back(r);
  };
  add(5, 0, false);
  add(2, 1, false);
  add(9, 0, true);
  add(1, 2, true);
  add(3, 0, false);
  c.sort_refs();
  std::vector<RefNum> got;
  for (const CellRef& r : c.refs) got.push_back(r.ref_num);
  EXPECT_EQ(got, (std::vector<RefNum>{{1, 2}, {9, 0}, {2, 1}, {3, 0}, {5, 0}}));
}

}  // namespace
}  // namespace lx::esm
