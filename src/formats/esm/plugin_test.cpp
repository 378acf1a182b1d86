// The index on plugins built in the test: framing errors, unknown types,
// lookups, and the header writer's record count.
#include <gtest/gtest.h>

#include "formats/esm/esm_test_util.h"
#include "formats/esm/plugin.h"
#include "formats/esm/plugin_writer.h"

namespace lx::esm {
namespace {

Header test_header() {
  Header h;
  h.author = "lxengine";
  h.description = "test";
  h.masters = {{"Morrowind.esm", 79837557}};
  return h;
}

std::vector<uint8_t> small_plugin() {
  PluginWriter w(test_header());
  RecordWriter& r = w.begin("STAT");
  r.zstring("NAME", "ex_rock_01");
  r.zstring("MODL", "x\\ex_rock_01.nif");
  w.end();
  w.begin("ZZZZ", 0x2000);  // unknown to everyone: kept
  r.raw("ABCD", test_bytes("xyz"));
  w.end();
  w.begin("STAT");
  r.zstring("NAME", "EX_ROCK_01");  // the same ID again: the later wins
  r.zstring("MODL", "x\\other.nif");
  w.end();
  return w.finish();
}

template <class Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Appends a raw record with the given data bytes and size field.
void put_record(std::vector<uint8_t>& out, std::string_view type, std::vector<uint8_t> data, uint32_t size) {
  ByteWriter w(out);
  w.chars(type);
  w.u32(size);
  w.u32(0);
  w.u32(0);
  w.bytes(data);
}

// A subrecord whose size field may lie about its data.
std::vector<uint8_t> sub(std::string_view tag, const std::vector<uint8_t>& data, uint32_t size) {
  std::vector<uint8_t> out(8 + data.size());
  std::memcpy(out.data(), tag.data(), 4);
  std::memcpy(out.data() + 4, &size, 4);
  std::copy(data.begin(), data.end(), out.begin() + 8);
  return out;
}

std::vector<uint8_t> cat(std::initializer_list<std::vector<uint8_t>> parts) {
  std::vector<uint8_t> out;
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::vector<uint8_t> header_only() {
  PluginWriter w(test_header());
  return w.finish();
}

TEST(EsmPlugin, IndexesRecordsAndCountsThem) {
  auto bytes = small_plugin();
  Plugin p = Plugin::view(bytes, "small.esp");
  EXPECT_EQ(p.size(), 3u);
  EXPECT_EQ(p.header().record_count, 3u);  // filled in by PluginWriter
  EXPECT_EQ(p.header().author, "lxengine");
  ASSERT_EQ(p.header().masters.size(), 1u);
  EXPECT_EQ(p.header().masters[0].size, 79837557u);
  EXPECT_EQ(p.record(0).type(), FourCC("STAT"));
  EXPECT_EQ(p.record(0).id(), "ex_rock_01");
  EXPECT_EQ(p.record(1).type(), FourCC("ZZZZ"));
  EXPECT_EQ(p.record(1).flags(), 0x2000u);
  EXPECT_TRUE(p.record(1).blocked());
  EXPECT_FALSE(p.record(1).has_id());
  EXPECT_EQ(p.record(1).subrecord_count(), 1u);
  auto counts = p.type_counts();
  EXPECT_EQ(counts[FourCC("STAT")], 2u);
  EXPECT_EQ(counts[FourCC("ZZZZ")], 1u);

  auto found = p.find("STAT", "Ex_Rock_01");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->offset(), p.record(2).offset());
  EXPECT_EQ(found->find("MODL")->str(), "x\\other.nif");
  EXPECT_FALSE(p.find("STAT", "nothing"));

  size_t stats = 0;
  p.for_each("STAT", [&](const RecordView& r) { stats += r.type() == FourCC("STAT"); });
  EXPECT_EQ(stats, 2u);
  size_t all = 0;
  for (const RecordView& r : p) all += r.raw().size() == r.size() + 16;
  EXPECT_EQ(all, 3u);
  EXPECT_LE(p.index_heap_bytes(), 64 * p.size());
}

TEST(EsmPlugin, SubrecordPastRecordEndNamesRecordAndId) {
  auto bytes = header_only();
  size_t at = bytes.size();
  auto name = sub("NAME", test_bytes(std::string_view("Balmora, Guild of Mages\0", 24)), 24);
  auto frmr = sub("FRMR", {1, 0}, 4);  // claims 4, has 2
  auto data = cat({name, frmr});
  put_record(bytes, "CELL", data, static_cast<uint32_t>(data.size()));
  std::string m = error_of([&] { Plugin::view(bytes, "x.esp"); });
  EXPECT_EQ(m, "x.esp: CELL 'Balmora, Guild of Mages' at " + hex_offset(at) + ": subrecord FRMR at " +
                   hex_offset(at + 16 + name.size() + 8) + ": needs 4 bytes, 2 remain");
}

TEST(EsmPlugin, FourGigabytesClaimedInOneKilobyteFailsAtOnce) {
  auto bytes = header_only();
  size_t at = bytes.size();
  put_record(bytes, "CELL", std::vector<uint8_t>(1000, 0), 0xFFFFFFF0u);
  std::string m = error_of([&] { Plugin::view(bytes, "huge.esp"); });
  EXPECT_NE(m.find("huge.esp: CELL at " + hex_offset(at)), std::string::npos) << m;
  EXPECT_NE(m.find("needs 4294967280 bytes, 1000 remain"), std::string::npos) << m;

  // The same claim on a subrecord inside a record of honest size.
  bytes = header_only();
  auto s = sub("VHGT", std::vector<uint8_t>(100, 0), 0xFFFFFFFFu);
  put_record(bytes, "LAND", s, static_cast<uint32_t>(s.size()));
  m = error_of([&] { Plugin::view(bytes, "huge.esp"); });
  EXPECT_NE(m.find("LAND at"), std::string::npos) << m;
  EXPECT_NE(m.find("subrecord VHGT"), std::string::npos) << m;
  EXPECT_NE(m.find("needs 4294967295 bytes, 100 remain"), std::string::npos) << m;
}

TEST(EsmPlugin, TruncatedRecordShowsTheIdItCouldRead) {
  auto bytes = small_plugin();
  bytes.resize(bytes.size() - 3);
  std::string m = error_of([&] { Plugin::view(bytes, "cut.esp"); });
  EXPECT_NE(m.find("STAT 'EX_ROCK_01'"), std::string::npos) << m;
  EXPECT_NE(m.find("remain"), std::string::npos) << m;
}

TEST(EsmPlugin, TrailingBytesShorterThanAHeaderFail) {
  auto bytes = small_plugin();
  size_t at = bytes.size();
  bytes.insert(bytes.end(), {'C', 'E', 'L', 'L', 0});
  std::string m = error_of([&] { Plugin::view(bytes, "tail.esp"); });
  EXPECT_EQ(m, "tail.esp: at " + hex_offset(at) + ": record header: needs 16 bytes, 5 remain");
}

TEST(EsmPlugin, SubrecordHeaderCutShort) {
  auto bytes = header_only();
  auto data = cat({sub("NAME", test_bytes(std::string_view("a\0", 2)), 2), {'M', 'O', 'D'}});
  put_record(bytes, "STAT", data, static_cast<uint32_t>(data.size()));
  std::string m = error_of([&] { Plugin::view(bytes, "s.esp"); });
  EXPECT_NE(m.find("STAT 'a' at"), std::string::npos) << m;
  EXPECT_NE(m.find("subrecord header: needs 8 bytes, 3 remain"), std::string::npos) << m;
}

TEST(EsmPlugin, EmptyStringWithStrayNulIsTolerated) {
  // MultiMark.esp's quirk: a size-0 field, then a stray 0 byte.
  auto bytes = header_only();
  auto data = cat({sub("NAME", test_bytes("ex_rock"), 7), sub("FNAM", {}, 0), {0},
                   sub("MODL", test_bytes(std::string_view("r.nif\0", 6)), 6)});
  put_record(bytes, "STAT", data, static_cast<uint32_t>(data.size()));
  Plugin p = Plugin::view(bytes, "mm.esp");
  ASSERT_EQ(p.size(), 1u);
  RecordView r = p.record(0);
  EXPECT_EQ(r.subrecord_count(), 3u);
  std::string tags;
  for (const Subrecord& s : r.subrecords()) tags += s.tag.str();
  EXPECT_EQ(tags, "NAMEFNAMMODL");
  EXPECT_EQ(r.find("MODL")->str(), "r.nif");
  EXPECT_EQ(write_plugin(p), bytes);
}

TEST(EsmPlugin, RefusesWhatIsNotTes3) {
  std::vector<uint8_t> tes4 = test_bytes("TES4");
  tes4.resize(64, 0);
  std::string m = error_of([&] { Plugin::view(tes4, "obl.esp"); });
  EXPECT_NE(m.find("not a TES3 plugin"), std::string::npos) << m;
  EXPECT_NE(m.find("'TES4'"), std::string::npos) << m;
  EXPECT_NE(error_of([] { Plugin::view({}, "e.esp"); }).find("empty file"), std::string::npos);
  std::vector<uint8_t> junk = test_bytes("\x01\x02garbage");
  EXPECT_NE(error_of([&] { Plugin::view(junk, "j.esp"); }).find("'\\x01\\x02ga'"), std::string::npos);
}

TEST(EsmPlugin, HeaderWithoutHedrFails) {
  std::vector<uint8_t> bytes;
  auto data = sub("MAST", test_bytes(std::string_view("a.esm\0", 6)), 6);
  put_record(bytes, "TES3", data, static_cast<uint32_t>(data.size()));
  EXPECT_NE(error_of([&] { Plugin::view(bytes, "h.esp"); }).find("no HEDR"), std::string::npos);
  // A short HEDR.
  bytes.clear();
  data = sub("HEDR", std::vector<uint8_t>(10, 0), 10);
  put_record(bytes, "TES3", data, static_cast<uint32_t>(data.size()));
  std::string m = error_of([&] { Plugin::view(bytes, "h.esp"); });
  EXPECT_NE(m.find("TES3 at 0x0: subrecord HEDR at 0x18: HEDR: needs 300 bytes, 10 remain"), std::string::npos)
      << m;
}

TEST(EsmPlugin, LyingHedrCountReservesNothingSilly) {
  Header h = test_header();
  PluginWriter w = PluginWriter::with_raw_header([&] {
    static std::vector<uint8_t> hb;
    hb.clear();
    RecordWriter rw(hb);
    h.record_count = 0xFFFFFFFF;
    h.save(rw);
    return parse_record(hb);
  }());
  RecordWriter& r = w.begin("GLOB");
  r.zstring("NAME", "x");
  w.end();
  auto bytes = w.finish();
  Plugin p = Plugin::view(bytes, "lie.esp");
  EXPECT_EQ(p.header().record_count, 0xFFFFFFFFu);  // the raw header was kept
  EXPECT_EQ(p.size(), 1u);
  EXPECT_LE(p.index_heap_bytes(), 64u);
}

TEST(EsmPlugin, PluginStaysValidWhenMoved) {
  auto bytes = small_plugin();
  Plugin a = Plugin::load(MappedFile::from_bytes(bytes, "m.esp"));
  Plugin b = std::move(a);
  EXPECT_EQ(b.name(), "m.esp");
  EXPECT_EQ(b.record(0).id(), "ex_rock_01");
  EXPECT_EQ(b.find("STAT", "ex_rock_01")->find("MODL")->str(), "x\\other.nif");
}

TEST(EsmRecordWriter, RefusesOversizedHeaderText) {
  Header h;
  h.author = std::string(33, 'a');
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  EXPECT_THROW(h.save(w), RefusedError);
}

TEST(EsmRecordWriter, AddRawChecksTheRecord) {
  PluginWriter w(test_header());
  std::vector<uint8_t> bad = {'S', 'T', 'A', 'T', 100, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_THROW(w.add_raw(Bytes(bad)), FormatError);
  EXPECT_EQ(w.record_count(), 0u);
}

TEST(EsmRecordWriter, CsTypeOrder) {
  EXPECT_LT(cs_type_rank("TES3"), cs_type_rank("GMST"));
  EXPECT_LT(cs_type_rank("STAT"), cs_type_rank("LIGH"));
  EXPECT_EQ(cs_type_rank("CELL"), cs_type_rank("LAND"));
  EXPECT_LT(cs_type_rank("CELL"), cs_type_rank("DIAL"));
  EXPECT_EQ(cs_type_rank("DIAL"), cs_type_rank("INFO"));
  EXPECT_LT(cs_type_rank("INFO"), cs_type_rank("QQQQ"));
}

}  // namespace
}  // namespace lx::esm
