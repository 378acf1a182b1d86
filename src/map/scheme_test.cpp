#include "map/scheme.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lx::map {
namespace {

std::vector<Grid> square(int lo, int hi) {
  std::vector<Grid> g;
  for (int y = lo; y <= hi; ++y)
    for (int x = lo; x <= hi; ++x) g.push_back({x, y});
  return g;
}

TEST(TileScheme, OneCellATileAtTheDefaultSize) {
  auto cells = square(-1, 1);
  TileScheme s = TileScheme::make(cells, 256);
  EXPECT_EQ(s.cells_per_block, 1);
  EXPECT_EQ(s.tiles_per_block, 1);
  EXPECT_EQ(s.block_count(), 9u);
  EXPECT_EQ(s.max_zoom, 2);  // 3 tiles across fit in 4
  EXPECT_EQ(s.tiles_x(2), 3);
  EXPECT_EQ(s.tiles_x(1), 2);
  EXPECT_EQ(s.tiles_x(0), 1);
  // North is up: the top-left block is the north-west cell (-1, 1).
  Block b = s.block(0);
  EXPECT_EQ(b.bx, -1);
  EXPECT_EQ(b.by, 1);
  EXPECT_EQ((s.cell_rect({0, 0})), (std::array<int64_t, 4>{256, 256, 512, 512}));
  EXPECT_EQ((s.cell_rect({1, -1})), (std::array<int64_t, 4>{512, 512, 768, 768}));
  // The world's origin is the south-west corner of cell (0, 0).
  auto p = s.world_px(0.0, 0.0);
  EXPECT_DOUBLE_EQ(p[0], 256.0);
  EXPECT_DOUBLE_EQ(p[1], 512.0);
}

TEST(TileScheme, SmallCellsShareATileAndNegativeGridsFloor) {
  auto cells = square(-3, 2);  // 6 cells across
  TileScheme s = TileScheme::make(cells, 64);
  EXPECT_EQ(s.cells_per_block, 4);
  EXPECT_EQ(s.block_px(), 256);
  // Blocks floor: -3 is in block -1 (cells -4..-1), 2 in block 0 (0..3).
  EXPECT_EQ(s.bx_min, -1);
  EXPECT_EQ(s.bx_max, 0);
  EXPECT_EQ(s.block_of({-1, -1}).bx, -1);
  EXPECT_EQ(s.block_of({-4, 3}).bx, -1);
  EXPECT_EQ(s.block_of({0, 3}).by, 0);
  EXPECT_EQ(s.max_zoom, 1);
  EXPECT_EQ(s.block_first_cell(s.block(0)).x, -4);
  // Cell (-4, 3) is the top-left corner.
  EXPECT_EQ((s.cell_rect({-4, 3})), (std::array<int64_t, 4>{0, 0, 64, 64}));
}

TEST(TileScheme, LargeCellsSpanTiles) {
  std::vector<Grid> cells{{5, 7}};
  TileScheme s = TileScheme::make(cells, 1024);
  EXPECT_EQ(s.tiles_per_block, 4);
  EXPECT_EQ(s.max_zoom, 2);
  EXPECT_EQ(s.tiles_x(2), 4);
}

TEST(TileScheme, RefusesBadSizesAndNoCells) {
  auto cells = square(0, 0);
  EXPECT_THROW(TileScheme::make(cells, 100), Error);
  EXPECT_THROW(TileScheme::make(cells, 8), Error);
  EXPECT_THROW(TileScheme::make({}, 256), Error);
}

TEST(TileScheme, JsonRoundTripAndChecks) {
  auto cells = square(-2, 5);
  TileScheme s = TileScheme::make(cells, 128);
  TileScheme r = TileScheme::from_json(s.to_json());
  EXPECT_EQ(r.key(), s.key());
  nlohmann::json bad = s.to_json();
  bad["max_zoom"] = 9;
  EXPECT_THROW(TileScheme::from_json(bad), Error);
  EXPECT_THROW(TileScheme::from_json(nlohmann::json::object()), Error);
  bad = s.to_json();
  bad["blocks"] = "x";
  EXPECT_THROW(TileScheme::from_json(bad), Error);
}

TEST(Shard, ParsesAndShares) {
  Shard s = Shard::parse("1/3");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 3);
  EXPECT_TRUE(s.owns(4));
  EXPECT_FALSE(s.owns(3));
  EXPECT_EQ(s.label(), "1/3");
  for (const char* bad : {"3/3", "-1/2", "1", "a/b", "0/0", "1/2x"}) EXPECT_THROW(Shard::parse(bad), Error) << bad;
  // Every item in exactly one shard.
  for (size_t i = 0; i < 20; ++i) {
    int owners = 0;
    for (int k = 0; k < 3; ++k) owners += Shard{k, 3}.owns(i);
    EXPECT_EQ(owners, 1);
  }
}

}  // namespace
}  // namespace lx::map
