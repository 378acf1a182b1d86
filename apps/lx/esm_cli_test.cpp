// lx esm stats / dump / generate and lx info on plugins.
#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/synthetic.h"
#include "lx/cli_test_support.h"

namespace lx {
namespace {

std::string esm_path(const std::filesystem::path& root, const char* rel) { return (root / "esm" / rel).string(); }

TEST(EsmCli, StatsJson) {
  LX_REQUIRE_REALDATA(root);
  std::string file = esm_path(root, "greatness7_tes3/all_types.esp");
  auto r = test::run_lx({"esm", "stats", file, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = r.json();
  EXPECT_EQ(j["file"], file);
  EXPECT_EQ(j["version"], 1.3);
  EXPECT_EQ(j["type"], "esp");
  EXPECT_EQ(j["author"], "");
  EXPECT_EQ(j["description"], "");
  ASSERT_EQ(j["masters"].size(), 3u);
  EXPECT_EQ(j["masters"][0]["name"], "Morrowind.esm");
  EXPECT_EQ(j["masters"][0]["size"], 79837557u);
  EXPECT_EQ(j["masters"][2]["name"], "Bloodmoon.esm");
  EXPECT_EQ(j["records"], 79);
  EXPECT_EQ(j["types"]["CELL"], 3);
  EXPECT_EQ(j["types"]["INFO"], 7);
  EXPECT_EQ(j["types"].size(), 42u);
  EXPECT_TRUE(r.err.empty()) << r.err;  // HEDR's count is right in this file
}

TEST(EsmCli, StatsCountsRecordsNotHedr) {
  LX_REQUIRE_REALDATA(root);
  auto r = test::run_lx({"esm", "stats", esm_path(root, "openmw_example_suite/template.omwgame"), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["records"], 1852);
  EXPECT_EQ(r.json()["hedr_record_count"], 1824);
  EXPECT_EQ(r.json()["types"]["GMST"], 1521);
  EXPECT_NE(r.err.find("HEDR says 1824 records, the file holds 1852"), std::string::npos) << r.err;
}

TEST(EsmCli, StatsEncodings) {
  LX_REQUIRE_REALDATA(root);
  std::string file = esm_path(root, "ortham_testing_plugins/Blank.esp");
  auto r = test::run_lx({"esm", "stats", file, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["description"], "\u20AC\u0192\u0160");  // cp1252 0x80 0x83 0x8A
  r = test::run_lx({"esm", "stats", file, "--json", "--encoding", "win1251"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["description"], "\u0402\u0453\u0409");  // the same bytes in cp1251
  r = test::run_lx({"esm", "stats", file, "--encoding", "win1250"});
  ASSERT_EQ(r.code, 0) << r.err;
  // 0x83 is unassigned in cp1250: the replacement character.
  EXPECT_NE(r.out.find("description:  \u20AC\uFFFD\u0160\n"), std::string::npos) << r.out;
  r = test::run_lx({"esm", "stats", file, "--encoding", "latin9"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown encoding"), std::string::npos) << r.err;
}

TEST(EsmCli, StatsText) {
  LX_REQUIRE_REALDATA(root);
  auto r = test::run_lx({"esm", "stats", esm_path(root, "ortham_testing_plugins/Blank - Master Dependent.esm")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("type:         esm (1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("master:       Blank.esm (0 bytes)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("records:      8 (HEDR says 10)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  GMST   8"), std::string::npos) << r.out;
}

TEST(EsmCli, BadFilesExitOne) {
  LX_REQUIRE_REALDATA(root);
  auto r = test::run_lx({"esm", "stats", esm_path(root, "not_tes3/pyffi_tes4_oblivion.esp")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("pyffi_tes4_oblivion.esp"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a TES3 plugin"), std::string::npos) << r.err;

  test::TempDir dir;
  std::vector<uint8_t> bytes = read_file(root / "esm/greatness7_tes3/all_types.esp");
  bytes.resize(12430);  // inside CELL 'test_exterior'
  write_file(dir / "cut.esp", bytes);
  r = test::run_lx({"esm", "dump", (dir / "cut.esp").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("cut.esp: CELL 'test_exterior' at 0x305F"), std::string::npos) << r.err;
  EXPECT_EQ(test::run_lx({"esm", "stats", (dir / "missing.esp").string()}).code, 1);
}

TEST(EsmCli, DumpTypedAndUntyped) {
  LX_REQUIRE_REALDATA(root);
  std::string file = esm_path(root, "greatness7_tes3/all_types.esp");
  auto r = test::run_lx({"esm", "dump", file, "--type", "CELL", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = r.json();
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[2]["id"], "test_interior");
  EXPECT_EQ(j[2]["offset"], 43049);
  const auto& cell = j[2]["fields"];
  EXPECT_EQ(cell["interior"], true);
  ASSERT_EQ(cell["refs"].size(), 39u);
  EXPECT_EQ(cell["temporary_count"], 20);
  const auto& door = cell["refs"][3];
  EXPECT_EQ(door["id"], "test_door");
  EXPECT_EQ(door["ref_num"]["index"], 5);
  EXPECT_EQ(door["scale"], 2.0);
  EXPECT_EQ(door["trap"], "weakening touch");
  EXPECT_EQ(door["lock_level"], 100);
  EXPECT_EQ(j[1]["fields"]["refs"][0]["ref_num"]["master"], 2);

  r = test::run_lx({"esm", "dump", file, "--id", "TEST_LIGHT", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  j = r.json();
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["type"], "LIGH");
  EXPECT_EQ(j[0]["fields"]["radius"], 16);
  EXPECT_EQ(j[0]["fields"]["color"], nlohmann::json::array({5, 6, 7}));
  EXPECT_EQ(j[0]["fields"]["flag_names"].size(), 6u);

  r = test::run_lx({"esm", "dump", file, "--type", "STAT", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()[0]["fields"]["model"], r.json()[1]["fields"]["model"]);
  EXPECT_FALSE(r.json()[0]["fields"]["model"].get<std::string>().empty());

  // No decoder for DIAL: the subrecord list.
  r = test::run_lx({"esm", "dump", file, "--type", "DIAL", "--id", "Alarm", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  j = r.json();
  ASSERT_EQ(j.size(), 1u);
  EXPECT_FALSE(j[0].contains("fields"));
  EXPECT_EQ(j[0]["subrecords"], nlohmann::json::parse(R"([{"tag":"NAME","size":6},{"tag":"DATA","size":1}])"));

  r = test::run_lx({"esm", "dump", file, "--type", "LAND", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()[0]["fields"]["grid"], nlohmann::json::array({-15, -8}));
  EXPECT_EQ(r.json()[0]["fields"]["textures"].size(), 16u);

  r = test::run_lx({"esm", "dump", file, "--type", "TES3"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("TES3 at 0x0 (421 bytes, flags 0x0, 7 subrecords)"), std::string::npos) << r.out;

  r = test::run_lx({"esm", "dump", file, "--type", "SKIL"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("  INDX 4\n  SKDT 24\n"), std::string::npos) << r.out;

  EXPECT_EQ(test::run_lx({"esm", "dump", file, "--type", "CELLS"}).code, 2);
}

TEST(EsmCli, DumpTextShowsReferencesOnePerLine) {
  LX_REQUIRE_REALDATA(root);
  auto r = test::run_lx(
      {"esm", "dump", esm_path(root, "greatness7_tes3/all_types.esp"), "--id", "Dagoth Ur, Facility Cavern"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("CELL 'Dagoth Ur, Facility Cavern' at 0xA6E8 (305 bytes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  refs:\n    - {"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"teleport_enabler\""), std::string::npos) << r.out;
}

TEST(EsmCli, Info) {
  LX_REQUIRE_REALDATA(root);
  auto r = test::run_lx({"info", esm_path(root, "ortham_testing_plugins/Blank.esm"), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = r.json();
  EXPECT_EQ(j["format"], "esm");
  EXPECT_EQ(j["version"], 1.2);
  EXPECT_EQ(j["type"], "esm");
  EXPECT_EQ(j["description"], "v5.0");
  EXPECT_EQ(j["records"], 10);
  EXPECT_TRUE(j["masters"].empty());
}

TEST(EsmCli, GenerateThenStats) {
  test::TempDir dir;
  std::string out = (dir / "synthetic.esm").string();
  auto r = test::run_lx({"esm", "generate", out, "--seed", "5", "--scale", "0.01", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  esm::SyntheticCounts want = esm::synthetic_counts({5, 0.01});
  EXPECT_EQ(r.json()["records"], want.total_records());
  auto s = test::run_lx({"esm", "stats", out, "--json"});
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(s.json()["records"], want.total_records());
  EXPECT_EQ(s.json()["hedr_record_count"], want.total_records());
  EXPECT_EQ(s.json()["types"]["LAND"], want.records.at("LAND"));
  EXPECT_EQ(s.json()["type"], "esm");
  EXPECT_TRUE(s.err.empty()) << s.err;
  EXPECT_EQ(test::run_lx({"esm", "generate", out, "--scale", "100"}).code, 2);
}

}  // namespace
}  // namespace lx
