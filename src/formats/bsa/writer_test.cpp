#include "formats/bsa/writer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "core/mapped_file.h"
#include "core/test_support.h"

namespace lx::bsa {

namespace {

Bytes as_bytes(std::string_view s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

std::string refusal(std::vector<PackEntry> in) {
  try {
    pack(in);
  } catch (const RefusedError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(BsaWriter, NormalisesSortsAndLaysOutLikeTheCS) {
  std::vector<PackEntry> in = {{"Textures/B.dds", as_bytes("bb")},
                               {"meshes\\A.nif", as_bytes("aaa")},
                               {"Icons//c.dds", as_bytes("c")}};
  std::vector<uint8_t> bytes = pack(in);
  Archive a = Archive::from_bytes(bytes);
  ASSERT_EQ(a.size(), 3u);
  std::vector<std::string> names;
  for (const Entry& e : a.entries()) {
    names.push_back(e.name);
    EXPECT_EQ(e.hash, hash_path(e.name));
  }
  for (size_t i = 1; i < a.size(); ++i) EXPECT_LT(a.entries()[i - 1].hash, a.entries()[i].hash);
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::string>{"icons\\c.dds", "meshes\\a.nif", "textures\\b.dds"}));
  // Names packed in table order, hash offset = 12 N + names.
  EXPECT_EQ(a.hash_offset(), 12 * 3 + (11 + 1) + (12 + 1) + (14 + 1));
  uint32_t at = 0;
  for (const Entry& e : a.entries()) {
    EXPECT_EQ(e.name_offset, at);
    at += static_cast<uint32_t>(e.name.size() + 1);
  }
  // Data alphabetical and contiguous.
  EXPECT_EQ(a.find("icons\\c.dds")->offset, 0u);
  EXPECT_EQ(a.find("meshes\\a.nif")->offset, 1u);
  EXPECT_EQ(a.find("textures\\b.dds")->offset, 4u);
  EXPECT_EQ(bytes.size(), a.data_start() + 6);
  EXPECT_TRUE(a.warnings().empty());
}

TEST(BsaWriter, RefusesDuplicateNames) {
  std::string m = refusal({{"meshes\\a.nif", as_bytes("1")}, {"Meshes/A.NIF", as_bytes("2")}});
  EXPECT_NE(m.find("entry 'meshes\\a.nif': duplicate name"), std::string::npos) << m;
}

TEST(BsaWriter, RefusesHashCollisions) {
  // Bytes 0 and 4 of the first half land on the same shift in `low`, and the
  // second half is the same, so these two distinct names share one hash.
  std::string a = "abcdefghijklmnop", b = "ebcdafghijklmnop";
  ASSERT_EQ(hash_path(a), hash_path(b));
  std::string m = refusal({{a, as_bytes("1")}, {b, as_bytes("2")}});
  EXPECT_NE(m.find("same hash"), std::string::npos) << m;
  EXPECT_NE(m.find(a), std::string::npos) << m;
  EXPECT_NE(m.find(b), std::string::npos) << m;
}

TEST(BsaWriter, RefusesNamesThatCannotBeExtractedSafely) {
  EXPECT_NE(refusal({{"..\\evil.txt", as_bytes("x")}}).find("'..' component"), std::string::npos);
  EXPECT_NE(refusal({{"a/../../evil.txt", as_bytes("x")}}).find("'..' component"), std::string::npos);
  EXPECT_NE(refusal({{"C:\\evil.txt", as_bytes("x")}}).find("drive letter"), std::string::npos);
  EXPECT_NE(refusal({{"", as_bytes("x")}}).find("empty name"), std::string::npos);
  EXPECT_NE(refusal({{"//", as_bytes("x")}}).find("empty name"), std::string::npos);
  EXPECT_NE(refusal({{std::string("a\0b", 3), as_bytes("x")}}).find("NUL"), std::string::npos);
}

TEST(BsaWriter, LayoutPathWritesWhatItIsGiven) {
  // The low-level path keeps a name pack() refuses, so tests can craft one.
  std::vector<LayoutEntry> layout = {{"..\\evil.txt", hash_path("..\\evil.txt"), 3, as_bytes("evil")}};
  Archive a = Archive::from_bytes(write_layout(layout));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a.entries()[0].name, "..\\evil.txt");
  EXPECT_EQ(a.entries()[0].offset, 3u);
  // The gap before the entry's data is zero-filled.
  Bytes all = a.file_bytes();
  EXPECT_EQ(all.size(), a.data_start() + 7);
  EXPECT_EQ(all[a.data_start()], 0);
  EXPECT_EQ(all[a.data_start() + 3], 'e');
}

TEST(BsaWriter, RewriteReproducesThePackedBytes) {
  std::vector<PackEntry> in;
  std::vector<std::string> data;
  for (int i = 0; i < 50; ++i) data.push_back(std::string(static_cast<size_t>(i * 7 % 23), static_cast<char>('a' + i % 26)));
  for (int i = 0; i < 50; ++i) in.push_back({"dir" + std::to_string(i % 5) + "\\file" + std::to_string(i) + ".bin", as_bytes(data[i])});
  std::vector<uint8_t> bytes = pack(in);
  Archive a = Archive::from_bytes(bytes);
  EXPECT_EQ(rewrite(a), bytes);
  for (int i = 0; i < 50; ++i) {
    Bytes b = a.bytes(*a.find(in[i].name));
    EXPECT_EQ(std::string(b.begin(), b.end()), data[i]);
  }
}

TEST(BsaWriter, PacksAFolder) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "Meshes/F");
  std::filesystem::create_directories(dir / "textures");
  write_file(dir / "Meshes/F/Chair.NIF", std::vector<uint8_t>{1, 2, 3});
  write_file(dir / "textures/tx_a.dds", std::vector<uint8_t>{4});
  write_file(dir / "out.bsa", std::vector<uint8_t>{9, 9});
  Archive a = Archive::from_bytes(pack_folder(dir.path(), CodePage::Win1252, dir / "out.bsa"));
  ASSERT_EQ(a.size(), 2u);
  ASSERT_NE(a.find("meshes\\f\\chair.nif"), nullptr);
  EXPECT_EQ(a.find("meshes\\f\\chair.nif")->name, "meshes\\f\\chair.nif");
  EXPECT_EQ(a.bytes(*a.find("meshes\\f\\chair.nif")).size(), 3u);
  EXPECT_EQ(a.find("out.bsa"), nullptr);
}

TEST(BsaWriter, PackFolderConvertsFileNamesToTheCodePage) {
  test::TempDir dir;
  write_file(dir / "caf\xC3\xA9.txt", std::vector<uint8_t>{1});  // "café" in UTF-8
  Archive a = Archive::from_bytes(pack_folder(dir.path()));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a.entries()[0].name, "caf\xE9.txt");
  EXPECT_EQ(a.entries()[0].hash, hash_path("caf\xE9.txt"));
}

TEST(BsaWriter, PackFolderOfAMissingFolderNamesIt) {
  test::TempDir dir;
  try {
    pack_folder(dir / "nope");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos);
  }
}

}  // namespace lx::bsa
