// lx batch end to end: every cell of the sample data to a PNG with
// batch.json and a contact sheet; two shards and a merge give the same
// pictures as one run; a rerun renders nothing; and what batch.json lists as
// missing per cell is what lx check reports for that cell.
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/cell.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/image/raster_reader.h"
#include "lx/cli_test_support.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

test::CliResult batch(const std::vector<std::string>& data, const fs::path& out, std::vector<std::string> extra,
                      int width = 160) {
  std::vector<std::string> args{"batch",   "--quiet", "--json", "--out", out.string(), "--width", std::to_string(width),
                                "--height", std::to_string(width * 9 / 16)};
  args.insert(args.end(), data.begin(), data.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return test::run_lx(args);
}

TEST(BatchCli, EveryCellToAPictureShardsEqualOneRunRerunDoesNothing) {
  test::Sample sample;
  test::TempDir dir;
  std::vector<std::string> data{"--openmw-cfg", sample.cfg};
  test::CliResult r = batch(data, dir / "one", {"--cells", "all"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["rendered"], sample::kExteriorCells + 2);
  nlohmann::json b = nlohmann::json::parse(read_file(dir / "one" / "batch.json"));
  ASSERT_EQ(b["cells"].size(), sample::kExteriorCells + 2);
  const nlohmann::json& hall = b["cells"][1];
  EXPECT_EQ(hall["label"], sample::kHallName);
  EXPECT_EQ(hall["file"], "cells/Lx_Sample_Hall.png");
  EXPECT_GT(hall["lights"].get<int>(), 10);
  EXPECT_TRUE(hall["camera"]["position"].is_array());
  EXPECT_GT(hall["timings"]["render_ms"].get<double>(), 0.0);
  EXPECT_TRUE(hall["missing"].empty());
  image::Image pic = image::decode_png(read_file(dir / "one/cells/Lx_Sample_Hall.png"), "hall");
  EXPECT_EQ(pic.width, 160u);
  image::Image sheet = image::decode_png(read_file(dir / "one/contact.png"), "contact");
  EXPECT_EQ(sheet.width, 4u + 8u * (192u + 4u));  // 8 columns of 192-pixel thumbnails
  EXPECT_EQ(b["contact"]["rows"], 2);
  std::vector<uint8_t> html = read_file(dir / "one/contact.html");
  EXPECT_NE(std::string(html.begin(), html.end()).find("Lx Sample Hall"), std::string::npos);

  for (const char* s : {"0/2", "1/2"}) ASSERT_EQ(batch(data, dir / "two", {"--cells", "all", "--shard", s}).code, 0);
  EXPECT_FALSE(fs::exists(dir / "two/batch.json"));
  ASSERT_EQ(test::run_lx({"batch", "--quiet", "--merge", (dir / "two").string()}).code, 0);
  for (const auto& e : fs::directory_iterator(dir / "one/cells"))
    EXPECT_TRUE(read_file(e.path()) == read_file(dir / "two/cells" / e.path().filename())) << e.path();
  EXPECT_TRUE(read_file(dir / "one/contact.png") == read_file(dir / "two/contact.png"));

  test::CliResult again = batch(data, dir / "one", {"--cells", "all"});
  ASSERT_EQ(again.code, 0);
  EXPECT_EQ(again.json()["rendered"], 0);
  EXPECT_EQ(again.json()["skipped"], sample::kExteriorCells + 2);
  // The same batch.json, timings included: nothing was redone.
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "one" / "batch.json")), b);
}

TEST(BatchCli, ChoosesCellsAndRefusesUnknownOnes) {
  test::Sample sample;
  test::TempDir dir;
  std::vector<std::string> data{"--openmw-cfg", sample.cfg};
  test::CliResult r = batch(data, dir / "a", {"--cells", "interiors", "--cells=0,0", "--cells", "lx sample hall"});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json b = nlohmann::json::parse(read_file(dir / "a" / "batch.json"));
  ASSERT_EQ(b["cells"].size(), 3u);  // the hall once, though named twice
  EXPECT_EQ(b["cells"][2]["file"], "cells/ext_0_0.png");
  test::CliResult bad = batch(data, dir / "b", {"--cells", "No Such Place"});
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("No Such Place"), std::string::npos) << bad.err;
  EXPECT_NE(batch(data, dir / "c", {}).code, 0);  // --cells is required
  test::CliResult early = test::run_lx({"batch", "--quiet", "--merge", (dir / "nothing").string()});
  EXPECT_NE(early.err.find("no batch here"), std::string::npos) << early.err;
}

// The entries of `missing` per kind, against lx check's view of the cell.
void expect_missing_as_check(const nlohmann::json& batch_cell, const nlohmann::json& check_cell) {
  std::set<std::string> models, textures, ids, check_models, check_textures, check_ids;
  for (const auto& m : batch_cell["missing"]) {
    std::string kind = m["kind"];
    if (kind == "model") models.insert(m["path"]);
    if (kind == "texture") textures.insert(m["path"]);
    if (kind == "record") ids.insert(m["id"]);
  }
  for (const auto& m : check_cell["models"])
    if (!m["present"].get<bool>() || m.contains("error")) check_models.insert(m["path"]);
  for (const auto& t : check_cell["textures"])
    if (t["resolved"].is_null()) check_textures.insert(t["name"]);
  for (const auto& [id, n] : check_cell["unresolved_ids"].items()) check_ids.insert(id);
  std::string cell = check_cell["name"];
  EXPECT_EQ(models, check_models) << cell;
  EXPECT_EQ(textures, check_textures) << cell;
  EXPECT_EQ(ids, check_ids) << cell;
  // What the picture went without is among what is missing: a model the
  // build drew as a placeholder, a texture it drew as the checker.
  for (const auto& d : batch_cell["dropped"]) {
    std::string kind = d["kind"];
    if (kind == "model") EXPECT_TRUE(models.count(d["path"])) << cell << ": " << d;
    if (kind == "texture") EXPECT_TRUE(textures.count(d["path"])) << cell << ": " << d;
    if (kind == "record") EXPECT_TRUE(ids.count(d["id"])) << cell << ": " << d;
  }
}

void expect_batch_matches_check(const std::vector<std::string>& data, size_t at_least_missing) {
  test::TempDir dir;
  test::CliResult r = batch(data, dir / "b", {"--cells", "all"}, 32);
  ASSERT_LE(r.code, 1) << r.err;  // warnings for what is missing
  std::vector<std::string> check{"check", "--quiet", "--json"};
  check.insert(check.end(), data.begin(), data.end());
  test::CliResult c = test::run_lx(check);
  ASSERT_LE(c.code, 1) << c.err;
  nlohmann::json b = nlohmann::json::parse(read_file(dir / "b" / "batch.json"));
  nlohmann::json cj = c.json();
  ASSERT_EQ(b["cells"].size(), cj["cells"].size());
  size_t missing = 0;
  for (size_t i = 0; i < b["cells"].size(); ++i) {
    ASSERT_EQ(b["cells"][i]["label"], cj["cells"][i]["name"]);
    ASSERT_FALSE(b["cells"][i].contains("error")) << b["cells"][i]["error"];
    expect_missing_as_check(b["cells"][i], cj["cells"][i]);
    missing += b["cells"][i]["missing"].size();
  }
  EXPECT_GE(missing, at_least_missing);
}

TEST(BatchCli, MissingPerCellEqualsLxCheck) {
  test::TempDir dir;
  fs::create_directories(dir / "Data/meshes");
  write_file(dir / "Data/meshes/bad.nif", std::vector<uint8_t>{'N', 'e', 't', 'I', 'm', 'm'});
  esm::Header h;
  esm::PluginWriter w(h);
  for (const char* id : {"bad", "gone"}) {
    esm::Object o;
    o.type = "STAT";
    o.id = id;
    o.model = std::string(id) + ".nif";
    w.add(o);
  }
  esm::Cell room;
  room.name = "Room";
  room.flags = esm::cell_flags::kInterior;
  for (uint32_t i = 1; i <= 3; ++i) {
    esm::CellRef r;
    r.ref_num = {i, 0};
    r.id = i == 1 ? "bad" : i == 2 ? "gone" : "never_defined";
    room.refs.push_back(r);
  }
  w.add(room);
  write_file(dir / "Data/mod.esp", w.finish());
  expect_batch_matches_check({"--data", (dir / "Data").string(), "--content", "mod.esp"}, 3);
}

TEST(BatchCli, OaabMissingPerCellEqualsLxCheck) {
  LX_REQUIRE_REALDATA(realdata);
  fs::path data = realdata / "mods" / "oaab" / "Data Files";
  expect_batch_matches_check({"--data", data.string(), "--content", "OAAB_Data.esm", "--content", "OAAB_Cells.ESP"}, 10);
}

}  // namespace
}  // namespace lx
