#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/bsa/hash.h"
#include "formats/bsa/writer.h"
#include "lx/cli_test_support.h"

namespace lx {

namespace {

namespace fs = std::filesystem;

Bytes as_bytes(std::string_view s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

std::string slurp(const fs::path& p) {
  std::vector<uint8_t> b = read_file(p);
  return std::string(b.begin(), b.end());
}

}  // namespace

TEST(BsaCli, ListJsonMatchesTheIndependentReader) {
  LX_REQUIRE_REALDATA(root);
  std::ifstream in(root / "bsa/EXPECTED_bsa.json");
  nlohmann::json exp = nlohmann::json::parse(in)["archives"];
  for (auto& [rel, a] : exp.items()) {
    auto r = test::run_lx({"bsa", "list", (root / "bsa" / rel).string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    nlohmann::json got = r.json();
    ASSERT_EQ(got.size(), a["files"].size());
    for (size_t i = 0; i < got.size(); ++i) {
      const auto& f = a["files"][i];
      EXPECT_EQ(got[i]["name"], f["name_cp1252"]);
      EXPECT_EQ(got[i]["size"], f["size"]);
      EXPECT_EQ(got[i]["offset"], f["abs_offset"]);
      std::string lo = f["hash_lo"].get<std::string>().substr(2), hi = f["hash_hi"].get<std::string>().substr(2);
      EXPECT_EQ(got[i]["hash"], lo + hi);
    }
  }
}

TEST(BsaCli, ListTable) {
  LX_REQUIRE_REALDATA(root);
  auto r = test::run_lx({"bsa", "list", (root / "bsa/bsa_rs/tes3_read_test/test.bsa").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("     0x162         574  1B0D3416F5D5F30E  share\\license.txt\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("characters\\character_0000.png"), std::string::npos);
  EXPECT_NE(r.out.find("2 files"), std::string::npos);
}

TEST(BsaCli, BadArchivesExitOneWithTheReason) {
  LX_REQUIRE_REALDATA(root);
  auto r = test::run_lx({"bsa", "list", (root / "bsa/bsa_rs/tes3_invalid_test/invalid_magic.bsa").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("invalid_magic.bsa: at 0x0: version field is 0x00000200"), std::string::npos) << r.err;
  r = test::run_lx({"bsa", "list", (root / "bsa/not_tes3/ortham_oblivion_blank.bsa").string(), "--json"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("version 0x67: an Oblivion archive"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  // lx info sends any archive magic to the BSA reader, which names the game.
  r = test::run_lx({"info", (root / "bsa/not_tes3/ortham_oblivion_blank.bsa").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("an Oblivion archive"), std::string::npos) << r.err;
  r = test::run_lx({"info", (root / "bsa/not_tes3/bsa_rs_fo4_guess.ba2").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("a Fallout 4"), std::string::npos) << r.err;
  r = test::run_lx({"bsa", "list", (root / "bsa/no-such.bsa").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no-such.bsa"), std::string::npos);
}

TEST(BsaCli, ExtractEqualsTheLooseCopies) {
  LX_REQUIRE_REALDATA(root);
  test::TempDir out;
  fs::path dir = root / "bsa/bsa_rs/tes3_read_test";
  auto r = test::run_lx({"bsa", "extract", (dir / "test.bsa").string(), (out / "x").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("extracted 2 files (828 bytes)"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(out / "x/share/license.txt"), slurp(dir / "share/License.txt"));
  EXPECT_EQ(slurp(out / "x/characters/character_0000.png"), slurp(dir / "characters/character_0000.png"));
}

TEST(BsaCli, ExtractMatch) {
  LX_REQUIRE_REALDATA(root);
  test::TempDir out;
  auto r = test::run_lx({"bsa", "extract", (root / "bsa/bsa_rs/tes3_read_test/test.bsa").string(), out.path().string(),
                         "--match", "CHARACTERS/*.PNG", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["extracted"], 1);
  EXPECT_TRUE(fs::exists(out / "characters/character_0000.png"));
  EXPECT_FALSE(fs::exists(out / "share"));
}

TEST(BsaCli, ExtractRefusesNamesOutsideTheFolderAndExtractsTheRest) {
  test::TempDir t;
  // The low-level writer keeps names that pack() would refuse.
  std::vector<bsa::LayoutEntry> layout;
  uint32_t at = 0;
  for (std::string name : {"..\\evil.txt", "good\\ok.txt", "c:\\drive.txt", "\\rooted.txt", "a\\..\\..\\up.txt"}) {
    layout.push_back({name, bsa::hash_path(name), at, as_bytes("data")});
    at += 4;
  }
  std::sort(layout.begin(), layout.end(), [](auto& a, auto& b) { return a.hash < b.hash; });
  write_file(t / "evil.bsa", bsa::write_layout(layout));
  fs::create_directories(t / "out");
  auto r = test::run_lx({"bsa", "extract", (t / "evil.bsa").string(), (t / "out").string(), "--json"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("refused entry name '..\\evil.txt': '..' component"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'c:\\drive.txt': drive letter"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'\\rooted.txt': absolute path"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'a\\..\\..\\up.txt'"), std::string::npos) << r.err;
  nlohmann::json j = r.json();
  EXPECT_EQ(j["extracted"], 1);
  EXPECT_EQ(j["refused"].size(), 4u);
  EXPECT_EQ(slurp(t / "out/good/ok.txt"), "data");
  // Nothing landed beside or above the output folder.
  EXPECT_FALSE(fs::exists(t / "evil.txt"));
  EXPECT_FALSE(fs::exists(t / "up.txt"));
  EXPECT_FALSE(fs::exists(t.path().parent_path() / "evil.txt"));
  size_t files = 0;
  for (auto& e : fs::recursive_directory_iterator(t.path()))
    if (e.is_regular_file()) ++files;
  EXPECT_EQ(files, 2u);  // evil.bsa and out/good/ok.txt
}

TEST(BsaCli, PackThenList) {
  test::TempDir t;
  fs::create_directories(t / "src/Meshes/F");
  write_file(t / "src/Meshes/F/Chair.NIF", std::vector<uint8_t>{1, 2, 3});
  write_file(t / "src/readme.txt", std::vector<uint8_t>{'h', 'i'});
  auto r = test::run_lx({"bsa", "pack", (t / "src").string(), (t / "out.bsa").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("packed 2 files into"), std::string::npos) << r.out;
  r = test::run_lx({"bsa", "list", (t / "out.bsa").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> names;
  for (auto& e : r.json()) names.push_back(e["name"]);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"meshes\\f\\chair.nif", "readme.txt"}));
  // Packing into the folder being packed leaves the archive itself out.
  r = test::run_lx({"bsa", "pack", (t / "src").string(), (t / "src/self.bsa").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = test::run_lx({"bsa", "pack", (t / "src").string(), (t / "src/self.bsa").string(), "--json"});
  EXPECT_EQ(r.json()["files"], 2);
}

TEST(BsaCli, Info) {
  LX_REQUIRE_REALDATA(root);
  auto r = test::run_lx({"info", (root / "bsa/bsa_rs/tes3_read_test/test.bsa").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = r.json();
  EXPECT_EQ(j["format"], "bsa");
  EXPECT_EQ(j["files"], 2);
  EXPECT_EQ(j["size"], 928);
  EXPECT_EQ(j["data_start"], 100);
  EXPECT_EQ(j["data_bytes"], 828);
  EXPECT_EQ(j["folders"]["share"], 1);
  r = test::run_lx({"info", (root / "bsa/bsa_rs/tes3_invalid_test/invalid_exhausted.bsa").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("0xCCCCCCCC"), std::string::npos) << r.err;
}

TEST(BsaCli, UsageErrors) {
  EXPECT_EQ(test::run_lx({"bsa"}).code, 2);
  EXPECT_EQ(test::run_lx({"bsa", "list"}).code, 2);
  EXPECT_EQ(test::run_lx({"bsa", "extract", "x.bsa"}).code, 2);
  EXPECT_EQ(test::run_lx({"bsa", "list", "x.bsa", "--encoding", "klingon"}).code, 2);
}

}  // namespace lx
