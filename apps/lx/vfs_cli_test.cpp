#include <gtest/gtest.h>

#include <map>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/bsa/writer.h"
#include "lx/cli_test_support.h"

namespace lx {

namespace {

namespace fs = std::filesystem;

void put(const fs::path& p, std::string_view s) {
  fs::create_directories(p.parent_path());
  write_file(p, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()));
}

void put_bsa(const fs::path& p, const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<bsa::PackEntry> in;
  for (auto& [name, data] : files) in.push_back({name, {reinterpret_cast<const uint8_t*>(data.data()), data.size()}});
  fs::create_directories(p.parent_path());
  write_file(p, bsa::pack(in));
}

// path -> provider
std::map<std::string, std::string> providers(const nlohmann::json& j) {
  std::map<std::string, std::string> m;
  for (auto& e : j) m[e["path"]] = e["provider"];
  return m;
}

}  // namespace

TEST(VfsCli, LsShowsWhereEachPathComesFrom) {
  test::TempDir t;
  put_bsa(t / "d1/base.bsa", {{"meshes\\a.nif", "archived"}, {"meshes\\b.nif", "archived"}});
  put(t / "d1/Meshes/A.NIF", "loose");
  put(t / "d2/meshes/b.nif", "later folder");
  auto r = test::run_lx({"vfs", "ls", "--data", (t / "d1").string(), "--data", (t / "d2").string(), "meshes/*", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto m = providers(r.json());
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(m["meshes\\a.nif"], (t / "d1").string());
  EXPECT_EQ(m["meshes\\b.nif"], (t / "d2").string());
  EXPECT_EQ(r.json()[0]["kind"], "folder");
  EXPECT_EQ(r.json()[0]["size"], 5);

  r = test::run_lx({"vfs", "ls", "--data", (t / "d1").string(), "*.nif"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("meshes\\a.nif  " + (t / "d1").string() + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("meshes\\b.nif  base.bsa\n"), std::string::npos) << r.out;
}

TEST(VfsCli, RealArchiveWithItsLooseCopies) {
  // Both entries of test.bsa also lie loose beside it: the loose files win.
  LX_REQUIRE_REALDATA(root);
  fs::path dir = root / "bsa/bsa_rs/tes3_read_test";
  auto r = test::run_lx({"vfs", "ls", "--data", dir.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto m = providers(r.json());
  EXPECT_EQ(m["share\\license.txt"], dir.string());
  EXPECT_EQ(m["characters\\character_0000.png"], dir.string());
  EXPECT_EQ(m["test.bsa"], dir.string());
  // With a second folder holding only the archive, its entries come from it.
  test::TempDir t;
  fs::copy_file(dir / "test.bsa", t / "Test.BSA");
  r = test::run_lx({"vfs", "ls", "--data", t.path().string(), "--archive", "test.bsa", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  m = providers(r.json());
  EXPECT_EQ(m["share\\license.txt"], "Test.BSA");
}

TEST(VfsCli, CorruptArchiveIsReportedAndTheRestListed) {
  test::TempDir t;
  put(t / "d/broken.bsa", "not an archive at all");
  put_bsa(t / "d/fine.bsa", {{"icons\\x.dds", "x"}});
  auto r = test::run_lx({"vfs", "ls", "--data", (t / "d").string(), "icons\\*", "--json"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("broken.bsa: at 0x0: version field is"), std::string::npos) << r.err;
  auto m = providers(r.json());
  EXPECT_EQ(m["icons\\x.dds"], "fine.bsa");
}

TEST(VfsCli, OpenmwCfgAndMorrowindIni) {
  test::TempDir t;
  put_bsa(t / "game/Data Files/Morrowind.bsa", {{"meshes\\m.nif", "m"}});
  put(t / "game/Data Files/Morrowind.esm", "esm");
  put(t / "mod & more/meshes/mod.nif", "mod");
  put(t / "openmw.cfg", "data=\"" + (t / "game/Data Files").string() + "\"\n" + "data=\"" +
                            (t / "mod && more").string() + "\"\n" +  // '&&' is an escaped '&'
                            "fallback-archive=morrowind.BSA\ncontent=Morrowind.esm\ndata=\"?userdata?data\"\n");
  auto r = test::run_lx({"vfs", "ls", "--openmw-cfg", (t / "openmw.cfg").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: openmw.cfg line 5"), std::string::npos) << r.err;
  auto m = providers(r.json());
  EXPECT_EQ(m["meshes\\m.nif"], "Morrowind.bsa");
  EXPECT_EQ(m["meshes\\mod.nif"], (t / "mod & more").string());

  r = test::run_lx({"vfs", "show", "--openmw-cfg", (t / "openmw.cfg").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["content"][0]["path"], (t / "game/Data Files/Morrowind.esm").string());

  put(t / "game/Morrowind.ini", "[Game Files]\r\nGameFile0=Morrowind.esm\r\nGameFile1=Missing.esp\r\n");
  r = test::run_lx({"vfs", "show", "--morrowind-ini", (t / "game/Morrowind.ini").string(), "--json"});
  EXPECT_EQ(r.code, 1);  // the missing plugin
  EXPECT_NE(r.err.find("content file 'Missing.esp' is not in any data folder"), std::string::npos) << r.err;
  nlohmann::json j = r.json();
  EXPECT_EQ(j["content"].size(), 2u);
  EXPECT_TRUE(j["content"][1]["path"].is_null());
  EXPECT_EQ(j["providers"][1]["name"], "Morrowind.bsa");
  EXPECT_EQ(j["providers"][1]["files_served"], 1);
}

TEST(VfsCli, EncodingOption) {
  test::TempDir t;
  put(t / "d/caf\xE9.txt", "x");  // a cp1251/cp1252 byte in the on-disk name
  auto r = test::run_lx({"vfs", "ls", "--data", (t / "d").string(), "--encoding", "win1252", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()[0]["path"], "caf\xC3\xA9.txt");
  r = test::run_lx({"vfs", "show", "--data", (t / "d").string(), "--encoding", "win1251", "--json"});
  EXPECT_EQ(r.json()["encoding"], "win1251");
  EXPECT_EQ(test::run_lx({"vfs", "ls", "--data", (t / "d").string(), "--encoding", "latin9"}).code, 2);
}

TEST(VfsCli, NoDataFolderIsAnError) {
  auto r = test::run_lx({"vfs", "ls"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no data folder"), std::string::npos);
  test::TempDir t;
  r = test::run_lx({"vfs", "ls", "--data", (t / "missing").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("data folder does not exist"), std::string::npos) << r.err;
}

}  // namespace lx
