// The reader's checks and lookups, on archives built in the test.
#include "formats/bsa/archive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <sstream>

#include "core/byte_writer.h"
#include "core/error.h"
#include "formats/bsa/writer.h"

namespace lx::bsa {

namespace {

Bytes as_bytes(std::string_view s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

std::string slurp(std::istream& in) {
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A header, records, name offsets, names, hashes and data, each given raw,
// so a test can break exactly one of them.
struct Raw {
  uint32_t version = 0x100;
  std::optional<uint32_t> hash_offset;
  std::optional<uint32_t> count;
  std::vector<std::pair<uint32_t, uint32_t>> records;  // size, offset
  std::vector<uint32_t> name_offsets;
  std::string names;
  std::vector<Hash> hashes;
  std::string data;

  std::vector<uint8_t> build() const {
    std::vector<uint8_t> out;
    ByteWriter w(out);
    uint32_t n = count.value_or(static_cast<uint32_t>(records.size()));
    w.u32(version);
    w.u32(hash_offset.value_or(static_cast<uint32_t>(12 * records.size() + names.size())));
    w.u32(n);
    for (auto [s, o] : records) w.u32(s), w.u32(o);
    for (uint32_t o : name_offsets) w.u32(o);
    w.chars(names);
    for (Hash h : hashes) w.u32(h.lo), w.u32(h.hi);
    w.chars(data);
    return out;
  }
};

Raw one_file() {
  Raw r;
  r.records = {{5, 0}};
  r.name_offsets = {0};
  r.names = std::string("a\\b.txt\0", 8);
  r.hashes = {hash_path("a\\b.txt")};
  r.data = "hello";
  return r;
}

std::string error_of(const std::vector<uint8_t>& bytes) {
  try {
    Archive::from_bytes(bytes, "crafted.bsa");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "(no error)";
}

std::vector<uint8_t> three_files() {
  std::string a = "first", b = "second file", c = "third!";
  std::vector<PackEntry> in = {
      {"Meshes/F/Furn_Chair.NIF", as_bytes(a)}, {"textures\\tx_a.dds", as_bytes(b)}, {"icons/x.dds", as_bytes(c)}};
  return pack(in);
}

}  // namespace

TEST(BsaArchive, ReadsWhatTheWriterPacked) {
  Archive a = Archive::from_bytes(three_files(), "three.bsa");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_TRUE(a.warnings().empty());
  for (size_t i = 1; i < a.size(); ++i) EXPECT_LT(a.entries()[i - 1].hash, a.entries()[i].hash);
  const Entry* e = a.find("meshes\\f\\furn_chair.nif");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->name, "meshes\\f\\furn_chair.nif");
  EXPECT_EQ(e->hash, hash_path("meshes\\f\\furn_chair.nif"));
  Bytes b = a.bytes(*e);
  EXPECT_EQ(std::string(b.begin(), b.end()), "first");
  EXPECT_EQ(a.find("MESHES/F/FURN_CHAIR.NIF"), e);
  EXPECT_EQ(a.find("/meshes//f/furn_chair.nif"), e);
  EXPECT_EQ(a.find("meshes\\f\\furn_chair.ni"), nullptr);
  EXPECT_EQ(a.find(""), nullptr);
  EXPECT_EQ(slurp(*a.open("Textures/TX_A.dds")), "second file");
}

TEST(BsaArchive, DataIsInNameOrder) {
  Archive a = Archive::from_bytes(three_files());
  // icons < meshes < textures
  EXPECT_EQ(a.find("icons\\x.dds")->offset, 0u);
  EXPECT_EQ(a.find("meshes\\f\\furn_chair.nif")->offset, 6u);
  EXPECT_EQ(a.find("textures\\tx_a.dds")->offset, 11u);
  EXPECT_EQ(a.data_start(), 12 + a.hash_offset() + 8 * a.size());
  EXPECT_EQ(a.file_offset(*a.find("textures\\tx_a.dds")), a.data_start() + 11);
}

TEST(BsaArchive, OpenOfAMissingEntryNamesIt) {
  Archive a = Archive::from_bytes(three_files(), "three.bsa");
  try {
    a.open("meshes\\nothing.nif");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("three.bsa"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("meshes\\nothing.nif"), std::string::npos);
  }
}

TEST(BsaArchive, EmptyArchive) {
  std::vector<uint8_t> bytes = pack({});
  EXPECT_EQ(bytes.size(), 12u);
  Archive a = Archive::from_bytes(bytes);
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(a.find("x"), nullptr);
}

TEST(BsaStream, ReadsAndSeeks) {
  std::string text = "0123456789abcdef";
  std::vector<PackEntry> in = {{"before", as_bytes("xx")}, {"t.txt", as_bytes(text)}, {"z", as_bytes("yy")}};
  Archive a = Archive::from_bytes(pack(in));
  auto s = a.open("t.txt");
  char buf[4] = {};
  s->read(buf, 4);
  EXPECT_EQ(std::string(buf, 4), "0123");
  EXPECT_EQ(s->tellg(), 4);
  s->seekg(-3, std::ios::end);
  EXPECT_EQ(s->get(), 'd');
  s->seekg(2, std::ios::cur);
  EXPECT_EQ(s->get(), EOF);  // the entry ends here, not at the next entry's bytes
  s->clear();
  s->seekg(10, std::ios::beg);
  EXPECT_EQ(s->get(), 'a');
  s->seekg(0, std::ios::end);
  EXPECT_EQ(s->tellg(), 16);
  // Out of range: the stream fails and keeps its position.
  s->seekg(17, std::ios::beg);
  EXPECT_TRUE(s->fail());
  s->clear();
  EXPECT_EQ(s->tellg(), 16);
  s->seekg(-1, std::ios::beg);
  EXPECT_TRUE(s->fail());
  s->clear();
  s->seekg(0);
  EXPECT_EQ(slurp(*s), text);
  // Reading past the end gives what there is.
  s->clear();
  s->seekg(12);
  char big[64];
  s->read(big, sizeof big);
  EXPECT_EQ(s->gcount(), 4);
  EXPECT_TRUE(s->eof());
  s->clear();
  s->seekg(1);
  s->unget();
  EXPECT_EQ(s->get(), '0');
}

TEST(BsaStream, StreamsAreIndependentAndOutliveTheArchive) {
  std::unique_ptr<std::istream> s1, s2;
  {
    Archive a = Archive::from_bytes(three_files());
    s1 = a.open("icons\\x.dds");
    s2 = a.open("icons\\x.dds");
    s1->seekg(3);
  }
  EXPECT_EQ(slurp(*s2), "third!");
  EXPECT_EQ(slurp(*s1), "rd!");
}

TEST(BsaStream, EmptyEntry) {
  std::vector<PackEntry> in = {{"empty", Bytes{}}};
  Archive a = Archive::from_bytes(pack(in));
  auto s = a.open("empty");
  EXPECT_EQ(s->get(), EOF);
  EXPECT_TRUE(a.bytes(*a.find("empty")).empty());
}

TEST(BsaArchive, UnsignedHashPackersAreAcceptedQuietly) {
  std::string name = "textures\\caf\xE9.dds", other = "meshes\\a.nif";
  std::vector<LayoutEntry> layout = {{name, hash_path_unsigned(name), 0, as_bytes("cafe")},
                                     {other, hash_path(other), 4, as_bytes("nif!")}};
  std::sort(layout.begin(), layout.end(), [](auto& a, auto& b) { return a.hash < b.hash; });
  Archive a = Archive::from_bytes(write_layout(layout));
  EXPECT_TRUE(a.warnings().empty()) << a.warnings().front();
  EXPECT_EQ(a.unsigned_hash_entries(), 1u);
  ASSERT_NE(a.find("Textures/CAF\xE9.DDS"), nullptr);
  EXPECT_EQ(a.find("textures\\caf\xE9.dds")->hash, hash_path_unsigned(name));
  EXPECT_NE(a.find("meshes/a.nif"), nullptr);
}

TEST(BsaArchive, WrongStoredHashIsAWarningAndTheEntryIsStillFound) {
  std::vector<LayoutEntry> layout = {{"meshes\\bad.nif", Hash{1, 2}, 0, as_bytes("x")}};
  Archive a = Archive::from_bytes(write_layout(layout));
  ASSERT_EQ(a.warnings().size(), 1u);
  EXPECT_NE(a.warnings()[0].find("meshes\\bad.nif"), std::string::npos);
  EXPECT_NE(a.warnings()[0].find("0000000100000002"), std::string::npos);
  EXPECT_NE(a.find("meshes/bad.nif"), nullptr);
}

TEST(BsaArchive, UnsortedTableAndDuplicateNamesAreWarnings) {
  // hash("b") < hash("a"), so this order is out of hash order.
  ASSERT_LT(hash_path("b"), hash_path("a"));
  std::vector<LayoutEntry> layout = {{"a", hash_path("a"), 0, as_bytes("1")},
                                     {"b", hash_path("b"), 1, as_bytes("2")},
                                     {"A", hash_path("a"), 2, as_bytes("3")}};
  Archive a = Archive::from_bytes(write_layout(layout));
  ASSERT_EQ(a.warnings().size(), 2u);
  EXPECT_NE(a.warnings()[0].find("not sorted"), std::string::npos);
  EXPECT_NE(a.warnings()[1].find("both named 'a'"), std::string::npos);
  EXPECT_EQ(a.bytes(*a.find("a"))[0], '1');
  EXPECT_EQ(a.bytes(*a.find("b"))[0], '2');
}

TEST(BsaArchive, NameWithUpperCaseIsFoundAndHashesAsTheGameDoes) {
  std::vector<LayoutEntry> layout = {{"Meshes\\Up.NIF", hash_path("meshes\\up.nif"), 0, as_bytes("u")}};
  Archive a = Archive::from_bytes(write_layout(layout));
  EXPECT_TRUE(a.warnings().empty());
  EXPECT_NE(a.find("meshes\\up.nif"), nullptr);
}

TEST(BsaArchiveErrors, Version) {
  Raw r = one_file();
  r.version = 0x200;
  std::string m = error_of(r.build());
  EXPECT_NE(m.find("crafted.bsa: at 0x0: version field is 0x00000200"), std::string::npos) << m;
}

TEST(BsaArchiveErrors, ShortHeader) {
  std::vector<uint8_t> b = {0, 1, 0, 0, 8, 0};
  EXPECT_NE(error_of(b).find("needs 12 bytes, the file has 6"), std::string::npos) << error_of(b);
  EXPECT_NE(error_of({}).find("needs 12 bytes"), std::string::npos);
}

TEST(BsaArchiveErrors, CountTooLargeForTheFile) {
  Raw r = one_file();
  r.count = 1000;
  std::string m = error_of(r.build());
  EXPECT_NE(m.find("at 0x8: file count 1000 needs at least 21000 bytes"), std::string::npos) << m;
  r.count = 0xFFFFFFFF;
  EXPECT_NE(error_of(r.build()).find("file count 4294967295"), std::string::npos);
}

TEST(BsaArchiveErrors, HashOffsetOutOfRange) {
  Raw r = one_file();
  r.hash_offset = 0x1000;
  std::string m = error_of(r.build());
  EXPECT_NE(m.find("at 0x4: hash table offset 0x1000 puts the hash table at 0x100C"), std::string::npos) << m;
  EXPECT_NE(m.find("past the end of the 45-byte file"), std::string::npos) << m;
  r.hash_offset = 8;  // below 12 * N: the tables would overlap
  m = error_of(r.build());
  EXPECT_NE(m.find("hash table offset 0x8 is smaller than the 12 bytes"), std::string::npos) << m;
}

TEST(BsaArchiveErrors, NameOffsetOutsideTheNameTable) {
  Raw r = one_file();
  r.name_offsets = {8};
  std::string m = error_of(r.build());
  EXPECT_NE(m.find("at 0x14: entry 0: name offset 0x8 lies outside the 8-byte name table"), std::string::npos) << m;
}

TEST(BsaArchiveErrors, NameNotTerminated) {
  Raw r = one_file();
  r.names = "a\\b.txtX";
  std::string m = error_of(r.build());
  EXPECT_NE(m.find("at 0x18: entry 0: name is not NUL-terminated inside the name table (which ends at 0x20)"),
            std::string::npos)
      << m;
}

TEST(BsaArchiveErrors, DataPastTheEnd) {
  Raw r = one_file();
  r.records = {{6, 0}};
  std::string m = error_of(r.build());
  EXPECT_NE(m.find("at 0xC: entry 0 'a\\b.txt': data at 0x28 (6 bytes) ends at 0x2E, past the end of the 45-byte file"),
            std::string::npos)
      << m;
  r.records = {{1, 0xFFFFFFFF}};
  EXPECT_NE(error_of(r.build()).find("past the end"), std::string::npos);
}

TEST(BsaArchiveErrors, TheValidBaseCaseReads) {
  Archive a = Archive::from_bytes(one_file().build());
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a.entries()[0].name, "a\\b.txt");
}

}  // namespace lx::bsa

namespace lx::bsa {

TEST(BsaArchive, ViewReadsBytesItDoesNotOwn) {
  std::vector<uint8_t> bytes = three_files();
  Archive a = Archive::view(bytes, "view.bsa");
  EXPECT_EQ(a.size(), 3u);
  EXPECT_EQ(a.file_bytes().data(), bytes.data());
  EXPECT_EQ(a.storage(), nullptr);
  EXPECT_EQ(slurp(*a.open("icons\\x.dds")), "third!");
  bytes[1] = 2;  // version 0x200
  EXPECT_THROW(Archive::view(bytes, "view.bsa"), FormatError);
}

}  // namespace lx::bsa
