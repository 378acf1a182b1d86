// Whole plugins generated from code with PluginWriter and read back.
#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/decode.h"
#include "formats/esm/esm_test_util.h"
#include "formats/esm/plugin_writer.h"

namespace lx::esm {
namespace {

std::vector<TypedRecord> sample_records() {
  std::vector<TypedRecord> out;
  out.push_back(GameSetting{0, "iMaxLevel", int32_t{100}, false});
  out.push_back(Global{0, "GameHour", 'f', 9.5f, false});
  out.push_back(LandTexture{0, "grass_01", 0, "tx_grass_01.tga", false});
  Region g;
  g.id = "Test Region";
  g.weather = {50, 50, 0, 0, 0, 0, 0, 0, 0, 0};
  g.map_color = 0x00204060;
  out.push_back(g);
  Object stat;
  stat.type = "STAT";
  stat.id = "ex_rock_01";
  stat.model = "x\\ex_rock_01.nif";
  out.push_back(stat);
  Object misc;
  misc.type = "MISC";
  misc.id = "misc_com_bucket_01";
  misc.name = "Bucket";
  misc.model = "m\\misc_com_bucket_01.nif";
  misc.other.push_back({"MCDT", std::vector<uint8_t>(12, 1)});
  out.push_back(misc);
  Light l;
  l.id = "light_fire";
  l.radius = 300;
  l.flags = light_flags::kFire | light_flags::kFlicker;
  out.push_back(l);
  Cell c;
  c.name = "";
  c.flags = cell_flags::kHasWater;
  c.grid_x = 1;
  c.grid_y = 2;
  CellRef r;
  r.ref_num = {1, 0};
  r.id = "ex_rock_01";
  r.pos.pos = {8192 + 10, 16384 + 20, 30};
  c.refs.push_back(r);
  r.ref_num = {2, 0};
  r.id = "light_fire";
  c.refs.push_back(r);
  c.temporary_count = 2;
  out.push_back(c);
  Land land;
  land.grid_x = 1;
  land.grid_y = 2;
  land.flags = land_flags::kHeights;
  land.heights = LandHeights{};
  land.heights->offset = -256;
  out.push_back(land);
  return out;
}

TEST(EsmPluginWriter, GeneratesAWholePlugin) {
  Header h;
  h.file_type = file_type::kEsp;
  h.author = "lxengine";
  h.description = "generated";
  h.masters = {{"Morrowind.esm", 79837557}};
  PluginWriter w(h);
  auto records = sample_records();
  for (const TypedRecord& t : records) std::visit([&](const auto& rec) { w.add(rec); }, t);
  // A raw record of a type nobody decodes, built in place.
  RecordWriter& rw = w.begin("DIAL");
  rw.zstring("NAME", "Background");
  rw.u8("DATA", 0);
  w.end();
  // And one copied from elsewhere.
  std::vector<uint8_t> other;
  RecordWriter ow(other);
  ow.begin("SOUN");
  ow.zstring("NAME", "Fire");
  ow.zstring("FNAM", "Fx\\envrn\\fire.wav");
  ow.end();
  w.add_raw(Bytes(other));
  EXPECT_EQ(w.record_count(), records.size() + 2);
  std::vector<uint8_t> bytes = w.finish();

  lx::test::TempDir dir;
  write_file(dir / "generated.esp", bytes);
  Plugin p = Plugin::open(dir / "generated.esp");
  ASSERT_EQ(p.size(), records.size() + 2);
  EXPECT_EQ(p.header().record_count, p.size());
  EXPECT_EQ(p.header().author, "lxengine");
  EXPECT_EQ(p.header().masters, h.masters);
  for (size_t i = 0; i < records.size(); ++i) {
    SCOPED_TRACE(i);
    std::optional<TypedRecord> back = decode(p.record(i));
    ASSERT_TRUE(back);
    EXPECT_TRUE(*back == records[i]);
  }
  EXPECT_EQ(p.record(records.size()).type(), FourCC("DIAL"));
  EXPECT_EQ(p.record(records.size()).id(), "Background");
  EXPECT_TRUE(std::equal(other.begin(), other.end(), p.record(records.size() + 1).raw().begin()));
  EXPECT_EQ(write_plugin(p), bytes);

  // The look-ups later layers use.
  EXPECT_EQ(find_object(p, "EX_ROCK_01")->model, "x\\ex_rock_01.nif");
  EXPECT_EQ(find_object(p, "light_fire")->type, FourCC("LIGH"));
  auto cell = find_exterior_cell(p, 1, 2);
  ASSERT_TRUE(cell);
  EXPECT_EQ(p.load<Cell>(*cell).refs.size(), 2u);
  EXPECT_FALSE(find_exterior_cell(p, 2, 1));
  auto land = find_land(p, 1, 2);
  ASSERT_TRUE(land);
  EXPECT_EQ(p.load<Land>(*land).heights->decode()[100], -2048.0f);
}

TEST(EsmPluginWriter, FinishLeavesTheWriterEmpty) {
  PluginWriter w{Header{}};
  w.add(Global{0, "x", 's', 1, false});
  auto first = w.finish();
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(w.record_count(), 0u);
  EXPECT_TRUE(w.finish().empty());
}

TEST(EsmPluginWriter, MisuseIsALogicError) {
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  EXPECT_THROW(w.end(), std::logic_error);
  EXPECT_THROW(w.zstring("NAME", "x"), std::logic_error);
  w.begin("STAT");
  EXPECT_THROW(w.begin("STAT"), std::logic_error);
  w.begin_sub("NAME");
  EXPECT_THROW(w.end(), std::logic_error);
  w.end_sub();
  w.end();
  EXPECT_EQ(parse_record(buf).subrecord_count(), 1u);
}

}  // namespace
}  // namespace lx::esm
