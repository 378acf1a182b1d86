// Every NIF of a real mod (realdata mods/oaab: 973 models made by modders in
// NifSkope and 3ds Max exporters) read as an independent reader found it
// (mods/EXPECTED_mods.json, "nifs"): block count, roots, block types, the
// texture slots per NiTexturingProperty, the junk 'has texture' values
// (any non-zero is true, as the game reads them), and every source texture
// name; and the model view of each builds.
#include <gtest/gtest.h>

#include <map>

#include "core/mapped_file.h"
#include "core/strings.h"
#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/model.h"
#include "formats/nif/nif_test_util.h"

namespace lx::nif {
namespace {

const std::map<std::string, size_t> kSlot = {{"base", 0}, {"dark", 1},   {"detail", 2}, {"gloss", 3},  {"glow", 4},
                                              {"bump", 5}, {"decal0", 6}, {"decal1", 7}, {"decal2", 8}, {"decal3", 9}};

TEST(NifRealMods, EveryOaabModelReadsAsTheIndependentReaderFound) {
  LX_REQUIRE_REALDATA(root);
  std::filesystem::path mods = root / "mods";
  nlohmann::json nifs = test::load_json(mods / "EXPECTED_mods.json")["oaab"]["nifs"];
  ASSERT_GT(nifs.size(), 900u);
  size_t files = 0, junk = 0, shapes = 0;
  for (const auto& [rel, e] : nifs.items()) {
    SCOPED_TRACE(rel);
    std::filesystem::path path = mods / "oaab/Data Files" / rel;
    if (!std::filesystem::exists(path)) {
      // EXPECTED gives lower-case-insensitive names; find the file's own case.
      for (const auto& f : std::filesystem::directory_iterator(path.parent_path()))
        if (iequals(f.path().filename().string(), path.filename().string())) path = f.path();
    }
    MappedFile mf = MappedFile::open(path);
    File f = File::read(mf.bytes());
    ++files;
    EXPECT_EQ(f.size(), e["num_blocks"].get<size_t>());
    EXPECT_EQ(f.roots, e["roots"].get<std::vector<int32_t>>());
    std::map<std::string, size_t> types;
    for (const auto& b : f.blocks) ++types[std::string(b->type())];
    EXPECT_EQ(types, (e["block_types"].get<std::map<std::string, size_t>>()));

    std::vector<size_t> slot_counts;
    for (const auto& b : f.blocks)
      if (const auto* t = dynamic_cast<const NiTexturingProperty*>(b.get())) slot_counts.push_back(t->maps.size());
    std::vector<size_t> want_counts = e["texture_slot_counts"].get<std::vector<size_t>>();
    std::sort(slot_counts.begin(), slot_counts.end());
    slot_counts.erase(std::unique(slot_counts.begin(), slot_counts.end()), slot_counts.end());
    std::sort(want_counts.begin(), want_counts.end());
    want_counts.erase(std::unique(want_counts.begin(), want_counts.end()), want_counts.end());
    EXPECT_EQ(slot_counts, want_counts);

    for (const auto& h : e["has_values_not_0_1"]) {
      const auto* t = dynamic_cast<const NiTexturingProperty*>(f.block(h["block"].get<int32_t>()));
      ASSERT_NE(t, nullptr);
      size_t slot = kSlot.at(h["slot"].get<std::string>());
      ASSERT_LT(slot, t->maps.size());
      EXPECT_EQ(t->maps[slot].has, h["value"].get<uint32_t>());
      EXPECT_NE(t->map(slot), nullptr) << "a non-zero 'has' is a present map";
      ++junk;
    }
    for (const auto& s : e["source_textures"]) {
      const auto* src = dynamic_cast<const NiSourceTexture*>(f.block(s["block"].get<int32_t>()));
      ASSERT_NE(src, nullptr);
      EXPECT_EQ(to_lower(src->file_name), to_lower(s["name"].get<std::string>()));
    }
    Model m = build_model(f);
    shapes += m.shapes.size();
  }
  EXPECT_EQ(files, nifs.size());
  EXPECT_GT(junk, 40u);
  EXPECT_GT(shapes, 1000u);
}

// A base map whose 'has' holds junk such as 144686544 is drawn with its
// texture, like a map whose 'has' is 1, on shapes and particle systems alike.
TEST(NifRealMods, JunkHasValuesGiveTexturedShapes) {
  LX_REQUIRE_REALDATA(root);
  std::filesystem::path mods = root / "mods";
  nlohmann::json oaab = test::load_json(mods / "EXPECTED_mods.json")["oaab"];
  size_t checked = 0;
  for (const auto& rel : oaab["nifs_with_has_values_not_0_1"]) {
    const auto& e = oaab["nifs"][rel.get<std::string>()];
    bool base = false;
    for (const auto& h : e["has_values_not_0_1"]) base = base || h["slot"] == "base";
    if (!base) continue;
    std::filesystem::path path = mods / "oaab/Data Files" / rel.get<std::string>();
    if (!std::filesystem::exists(path))
      for (const auto& f : std::filesystem::directory_iterator(path.parent_path()))
        if (iequals(f.path().filename().string(), path.filename().string())) path = f.path();
    MappedFile mf = MappedFile::open(path);
    Model m = build_model(File::read(mf.bytes()));
    size_t textured = 0;
    for (const Shape& s : m.shapes) textured += s.state.texturing.base().present && !s.state.texturing.base().file.empty();
    for (const ParticleShape& p : m.particles)
      textured += p.state.texturing.base().present && !p.state.texturing.base().file.empty();
    EXPECT_GT(textured, 0u) << rel;
    ++checked;
  }
  EXPECT_GT(checked, 20u);
}

}  // namespace
}  // namespace lx::nif
