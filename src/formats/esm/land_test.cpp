// LAND: height deltas both ways, the VTEX swizzle, and the real terrain of
// all_types.esp and template.omwgame written back exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include "core/test_support.h"
#include "formats/esm/decode.h"
#include "formats/esm/land.h"
#include "formats/esm/plugin.h"

namespace lx::esm {
namespace {

// The decoding rule written out independently: a vertex is the offset plus
// the first-column deltas of every row up to its own, plus its row's deltas
// up to its column.
float reference_height(const LandHeights& h, int x, int y) {
  double v = h.offset;
  for (int j = 0; j <= y; ++j) v += h.deltas[j * 65];
  for (int i = 1; i <= x; ++i) v += h.deltas[y * 65 + i];
  return static_cast<float>(v * 8);
}

TEST(EsmLand, VhgtDecodesToAbsoluteHeights) {
  LandHeights h;
  h.offset = -32;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(-20, 20);
  for (auto& v : h.deltas) v = static_cast<int8_t>(d(rng));
  auto world = h.decode();
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 65; ++x) ASSERT_EQ(world[y * 65 + x], reference_height(h, x, y)) << x << "," << y;
  // A flat field: every vertex at the offset.
  LandHeights flat;
  flat.offset = 10;
  for (float v : flat.decode()) ASSERT_EQ(v, 80.0f);
}

TEST(EsmLand, VhgtEncodeDecodeRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> d(-100, 100);
  LandHeights h;
  h.offset = 17;
  for (auto& v : h.deltas) v = static_cast<int8_t>(d(rng));
  auto world = h.decode();
  // With the stored offset, the deltas come back exactly.
  EXPECT_EQ(LandHeights::encode(world, h.offset).deltas, h.deltas);
  // With the default offset (the first vertex) the heights do.
  LandHeights again = LandHeights::encode(world);
  EXPECT_EQ(again.decode(), world);

  // Arbitrary heights land within half a step (4 units) of where they were.
  std::array<float, kLandVertices> wavy;
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 65; ++x) wavy[y * 65 + x] = 600.0f * std::sin(x * 0.1f) * std::cos(y * 0.13f) - 100.0f;
  auto back = LandHeights::encode(wavy).decode();
  for (size_t i = 0; i < kLandVertices; ++i) ASSERT_LE(std::fabs(back[i] - wavy[i]), 4.0f) << i;
}

TEST(EsmLand, SteepStepIsClampedAndCaughtUp) {
  std::array<float, kLandVertices> world{};
  for (int y = 0; y < 65; ++y)
    for (int x = 32; x < 65; ++x) world[y * 65 + x] = 8.0f * 400;  // a 400-step cliff
  LandHeights h = LandHeights::encode(world);
  EXPECT_EQ(h.deltas[32], 127);
  EXPECT_EQ(h.deltas[33], 127);
  EXPECT_EQ(h.deltas[34], 127);
  EXPECT_EQ(h.deltas[35], 400 - 3 * 127);
  auto back = h.decode();
  for (int y = 0; y < 65; ++y) {
    EXPECT_EQ(back[y * 65 + 31], 0.0f);
    for (int x = 35; x < 65; ++x) ASSERT_EQ(back[y * 65 + x], 3200.0f) << x << "," << y;
  }
}

TEST(EsmLand, VtexSwizzle) {
  std::array<uint16_t, kLandTextures> stored;
  std::iota(stored.begin(), stored.end(), 0);
  auto grid = vtex_to_grid(stored);
  // k = ((y1 * 4 + x1) * 4 + y2) * 4 + x2 goes to (y1 * 4 + y2) * 16 + x1 * 4 + x2.
  EXPECT_EQ(grid[0], 0);
  EXPECT_EQ(grid[1], 1);     // x2 = 1
  EXPECT_EQ(grid[16], 4);    // y2 = 1
  EXPECT_EQ(grid[4], 16);    // x1 = 1
  EXPECT_EQ(grid[64], 64);   // y1 = 1
  EXPECT_EQ(grid[3 * 16 + 3], 15);  // the last of the first block
  EXPECT_EQ(grid[5 * 16 + 6], ((1 * 4 + 1) * 4 + 1) * 4 + 2);
  EXPECT_EQ(grid[255], 255);
  std::set<uint16_t> seen(grid.begin(), grid.end());
  EXPECT_EQ(seen.size(), 256u);  // a permutation
  EXPECT_EQ(grid_to_vtex(grid), stored);
}

TEST(EsmLand, WorldMapHeights) {
  std::array<float, kLandVertices> up, down;
  up.fill(1280.0f);
  down.fill(-160.0f);
  for (int8_t v : world_map_heights(up)) ASSERT_EQ(v, 10);
  for (int8_t v : world_map_heights(down)) ASSERT_EQ(v, -10);
  std::array<float, kLandVertices> high;
  high.fill(1e6f);
  EXPECT_EQ(world_map_heights(high)[40], 127);
}

TEST(EsmLand, RealTerrainRewritesExactly) {
  LX_REQUIRE_REALDATA(root);
  for (const char* file : {"esm/greatness7_tes3/all_types.esp", "esm/openmw_example_suite/template.omwgame"}) {
    SCOPED_TRACE(file);
    Plugin p = Plugin::open(root / file);
    size_t lands = 0;
    p.for_each("LAND", [&](const RecordView& r) {
      Land l = p.load<Land>(r);
      ++lands;
      ASSERT_TRUE(l.heights);
      EXPECT_EQ(l.normals.size(), kLandVertices * 3);
      EXPECT_EQ(l.colors.size(), kLandVertices * 3);
      EXPECT_EQ(l.world_map.size(), 81u);
      ASSERT_TRUE(l.textures);
      // Heights decoded and encoded against the stored offset give the deltas back.
      auto world = l.heights->decode();
      LandHeights enc = LandHeights::encode(world, l.heights->offset);
      EXPECT_EQ(enc.deltas, l.heights->deltas);
      // The typed record written back is the record as it was.
      std::vector<uint8_t> buf;
      RecordWriter w(buf);
      l.save(w);
      ASSERT_EQ(buf.size(), r.raw().size());
      EXPECT_TRUE(std::equal(buf.begin(), buf.end(), r.raw().begin()));
    });
    EXPECT_EQ(lands, 1u);
  }
}

TEST(EsmLand, RealTerrainValues) {
  LX_REQUIRE_REALDATA(root);
  Plugin p = Plugin::open(root / "esm/greatness7_tes3/all_types.esp");
  auto r = find_land(p, -15, -8);
  ASSERT_TRUE(r);
  Land l = p.load<Land>(*r);
  EXPECT_EQ(l.grid_x, -15);
  EXPECT_EQ(l.grid_y, -8);
  EXPECT_EQ(l.flags, 0x0Fu);
  EXPECT_TRUE(l.heights_valid());
  EXPECT_TRUE(l.colors_valid());
  EXPECT_TRUE(l.textures_valid());
  EXPECT_EQ(l.heights->offset, -256.0f);
  EXPECT_EQ(l.heights->decode()[0], -2048.0f);
  EXPECT_FALSE(find_land(p, 0, 0));

  // template.omwgame (OpenMW-CS) carries every field with DATA = 0: as in
  // OpenMW, what is present is used.
  Plugin t = Plugin::open(root / "esm/openmw_example_suite/template.omwgame");
  Land tl = t.load<Land>(*find_land(t, 0, 0));
  EXPECT_EQ(tl.flags, 0u);
  EXPECT_TRUE(tl.heights);
  EXPECT_TRUE(tl.heights_valid());
  EXPECT_TRUE(tl.colors_valid());
  EXPECT_TRUE(tl.textures_valid());
  EXPECT_EQ(tl.normals.size(), kLandVertices * 3);
  EXPECT_EQ(tl.heights->offset, std::bit_cast<float>(0xC2EE0000u));
}

TEST(EsmLand, BuiltLandRoundTripsAndShortFieldsFail) {
  Land l;
  l.grid_x = -3;
  l.grid_y = 12;
  l.flags = land_flags::kHeights | land_flags::kTextures;
  std::array<float, kLandVertices> world;
  for (size_t i = 0; i < kLandVertices; ++i) world[i] = static_cast<float>((i % 65) * 8);
  l.heights = LandHeights::encode(world);
  l.world_map.assign(81, 3);
  std::array<uint16_t, kLandTextures> tex;
  std::iota(tex.begin(), tex.end(), 1);
  l.textures = tex;
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  l.save(w);
  Land back = Land::load(parse_record(buf));
  EXPECT_EQ(back, l);
  EXPECT_EQ(back.heights->decode(), world);

  std::vector<uint8_t> bad;
  RecordWriter b(bad);
  b.begin("LAND");
  b.raw("INTV", std::vector<uint8_t>(8, 0));
  b.raw("VHGT", std::vector<uint8_t>(100, 0));
  b.end();
  try {
    Land::load(parse_record(bad));
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("LAND at 0x0: subrecord VHGT"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("VHGT: needs 4229 bytes, 100 remain"), std::string::npos) << e.what();
  }
}

// OpenMW-CS writes DATA = 0 beside a full set of subrecords; the
// Construction Set may set flags for subrecords it then leaves out. Either
// way the subrecords decide, and DATA survives a rewrite.
TEST(EsmLand, PresentSubrecordsAreUsedWhateverDataSays) {
  Land full;
  full.flags = 0;
  std::array<float, kLandVertices> world;
  for (size_t i = 0; i < kLandVertices; ++i) world[i] = static_cast<float>((i / 65) * 16);
  full.heights = LandHeights::encode(world);
  full.normals.assign(kLandVertices * 3, 0);
  full.world_map.assign(81, 1);
  full.colors.assign(kLandVertices * 3, 200);
  std::array<uint16_t, kLandTextures> tex{};
  tex[5] = 3;
  full.textures = tex;
  std::vector<uint8_t> buf;
  RecordWriter w(buf);
  full.save(w);
  Land back = Land::load(parse_record(buf));
  EXPECT_EQ(back.flags, 0u);
  EXPECT_TRUE(back.heights_valid());
  EXPECT_TRUE(back.colors_valid());
  EXPECT_TRUE(back.textures_valid());
  EXPECT_EQ(back.heights->decode(), world);
  EXPECT_EQ(back, full);

  Land empty;
  empty.flags = land_flags::kHeights | land_flags::kColors | land_flags::kTextures;
  std::vector<uint8_t> buf2;
  RecordWriter w2(buf2);
  empty.save(w2);
  Land none = Land::load(parse_record(buf2));
  EXPECT_EQ(none.flags, 7u);
  EXPECT_FALSE(none.heights_valid());
  EXPECT_FALSE(none.colors_valid());
  EXPECT_FALSE(none.textures_valid());
}

}  // namespace
}  // namespace lx::esm
