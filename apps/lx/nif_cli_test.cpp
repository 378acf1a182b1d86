// lx nif dump | tree and lx info on NIF files.
#include <gtest/gtest.h>

#include <functional>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/nif/builder.h"
#include "lx/cli_test_support.h"

namespace lx {
namespace {

std::filesystem::path write_box(const test::TempDir& dir) {
  nif::Builder b;
  auto node = b.add_node(b.root(), "Crate", {{}, {5, 6, 7}, 1});
  auto box = b.add_shape(node, "Box", nif::make_box({1, 1, 1}));
  b.add_texturing(box, nif::TexturingSpec{}.base({"tx_crate.dds"}).glow({"tx_crate_glow.dds"}));
  auto path = dir / "box.nif";
  write_file(path, b.write());
  return path;
}

TEST(NifCli, DumpJsonMatchesExpectedOffsets) {
  LX_REQUIRE_REALDATA(rd);
  auto expected = nlohmann::json::parse(read_file(rd / "nif" / "EXPECTED_blocks.json"));
  for (const char* rel : {"greatness7_tes3/all_types.nif", "niftools_blender/dance.nif"}) {
    SCOPED_TRACE(rel);
    auto r = test::run_lx({"nif", "dump", (rd / "nif" / rel).string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = r.json();
    const auto& ex = expected[rel];
    EXPECT_EQ(j["version"], "4.0.0.2");
    EXPECT_EQ(j["roots"], ex["roots"]);
    ASSERT_EQ(j["blocks"].size(), ex["blocks"].size());
    for (size_t i = 0; i < j["blocks"].size(); ++i) {
      const auto& got = j["blocks"][i];
      const auto& want = ex["blocks"][i];
      EXPECT_EQ(got["index"], want["i"]);
      EXPECT_EQ(got["type"], want["type"]);
      EXPECT_EQ(got["offset"], want["offset"]);
      EXPECT_EQ(got["end"], want["end"]);
      EXPECT_EQ(got["name"], want.value("name", std::string()));
    }
  }
}

TEST(NifCli, DumpTextListsBlocks) {
  test::TempDir dir;
  auto path = write_box(dir);
  auto r = test::run_lx({"nif", "dump", path.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("NiTriShapeData"), std::string::npos);
  EXPECT_NE(r.out.find("0x30"), std::string::npos);  // block 0 starts after the 48-byte header
  EXPECT_NE(r.out.find("roots: 0"), std::string::npos);
}

TEST(NifCli, TreeShowsShapesTransformsAndTextures) {
  test::TempDir dir;
  auto path = write_box(dir);
  auto r = test::run_lx({"nif", "tree", path.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = r.json();
  ASSERT_EQ(j["roots"].size(), 1u);
  const auto& root = j["roots"][0];
  EXPECT_EQ(root["type"], "NiNode");
  EXPECT_EQ(root["name"], "Scene Root");
  const auto& crate = root["children"][0];
  EXPECT_EQ(crate["name"], "Crate");
  EXPECT_EQ(crate["translation"], nlohmann::json({5, 6, 7}));
  const auto& box = crate["children"][0];
  EXPECT_EQ(box["type"], "NiTriShape");
  EXPECT_EQ(box["shape"]["vertices"], 24);
  EXPECT_EQ(box["shape"]["triangles"], 12);
  EXPECT_EQ(box["shape"]["textures"], nlohmann::json({"tx_crate.dds", "tx_crate_glow.dds"}));

  auto t = test::run_lx({"nif", "tree", path.string()});
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("NiTriShape 'Box'"), std::string::npos);
  EXPECT_NE(t.out.find("24 vertices, 12 triangles"), std::string::npos);
  EXPECT_NE(t.out.find("tx_crate.dds"), std::string::npos);
}

TEST(NifCli, TreeWalksEveryLevelOfARealFile) {
  LX_REQUIRE_REALDATA(rd);
  auto r = test::run_lx({"nif", "tree", (rd / "nif" / "niftools_blender" / "bb_skinf_br.nif").string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  // Count the shapes found at any depth.
  size_t shapes = 0, deepest = 0;
  std::function<void(const nlohmann::json&, size_t)> walk = [&](const nlohmann::json& n, size_t depth) {
    deepest = std::max(deepest, depth);
    if (n.contains("shape")) ++shapes;
    if (n.contains("children"))
      for (const auto& c : n["children"]) walk(c, depth + 1);
  };
  nlohmann::json j = r.json();
  for (const auto& root : j["roots"]) walk(root, 0);
  EXPECT_GT(shapes, 0u);
  EXPECT_GT(deepest, 2u);
}

TEST(NifCli, InfoSummarisesANif) {
  test::TempDir dir;
  auto path = write_box(dir);
  auto r = test::run_lx({"info", path.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = r.json();
  EXPECT_EQ(j["format"], "nif");
  EXPECT_EQ(j["version"], "4.0.0.2");
  EXPECT_EQ(j["blocks"], 7);
  EXPECT_EQ(j["roots"], 1);
  EXPECT_EQ(j["shapes"], 1);
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["textures"], nlohmann::json({"tx_crate.dds", "tx_crate_glow.dds"}));
}

TEST(NifCli, BadFilesExitOneWithTheReason) {
  LX_REQUIRE_REALDATA(rd);
  auto other = rd / "nif" / "not_4.0.0.2" / "gamebryo_20.0.0.5_readable.nif";
  auto r = test::run_lx({"nif", "dump", other.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("20.0.0.5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gamebryo_20.0.0.5_readable.nif"), std::string::npos) << r.err;

  test::TempDir dir;
  auto path = write_box(dir);
  auto bytes = read_file(path);
  bytes.resize(bytes.size() / 2);
  write_file(dir / "cut.nif", bytes);
  auto c = test::run_lx({"nif", "tree", (dir / "cut.nif").string()});
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.err.find("cut.nif"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("remain"), std::string::npos) << c.err;
}

}  // namespace
}  // namespace lx
