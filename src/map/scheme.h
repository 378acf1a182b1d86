// Where every exterior cell goes on a slippy map (XYZ tiles of 256x256, zoom
// 0 a single tile holding the whole world). Cells are rendered in blocks: a
// block is one render, the unit of work a shard takes. With P pixels per
// cell, a block is max(1, 256/P) cells on a side and cuts into
// max(1, P/256) tiles on a side, so a tile never needs two renders and a
// cell never lands in two shards.
//
// Pixels are counted at the full zoom from the top-left of the map's
// rectangle: x grows to the east, y to the south (north is up), as Leaflet's
// CRS.Simple and every image viewer expect.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace lx::map {

inline constexpr int kTileSize = 256;
inline constexpr double kCellUnits = 8192.0;  // world units per exterior cell side (FORMATS.md 1.5)

struct Grid {
  int32_t x = 0, y = 0;
  auto operator<=>(const Grid&) const = default;
};

struct Block {
  int32_t bx = 0, by = 0;  // holds cells [bx*k, bx*k + k) x [by*k, by*k + k), k = cells_per_block
  int col = 0, row = 0;    // in blocks from the map's top-left
};

struct TileScheme {
  int px_per_cell = 256;
  int cells_per_block = 1;
  int tiles_per_block = 1;
  int32_t bx_min = 0, bx_max = 0, by_min = 0, by_max = 0;  // the blocks of the map's rectangle
  int max_zoom = 0;

  // The scheme for these cells. Throws lx::Error when `cells` is empty or
  // px_per_cell is not a power of two from 16 to 4096.
  static TileScheme make(std::span<const Grid> cells, int px_per_cell);

  int block_cols() const { return bx_max - bx_min + 1; }
  int block_rows() const { return by_max - by_min + 1; }
  size_t block_count() const { return size_t(block_cols()) * size_t(block_rows()); }
  // Row by row from the north-west, the order shards share blocks out in.
  Block block(size_t index) const;
  Block block_of(Grid cell) const;
  int block_px() const { return cells_per_block * px_per_cell; }  // side of a block's render
  // The cells a block holds, south-west first.
  Grid block_first_cell(const Block& b) const { return {b.bx * cells_per_block, b.by * cells_per_block}; }

  int tiles_x(int zoom) const;
  int tiles_y(int zoom) const;
  // The map's size in pixels at the full zoom.
  int64_t width_px() const { return int64_t(block_cols()) * block_px(); }
  int64_t height_px() const { return int64_t(block_rows()) * block_px(); }
  // A cell's rectangle at the full zoom: left, top, right, bottom.
  std::array<int64_t, 4> cell_rect(Grid cell) const;
  // A world position (game units) at the full zoom.
  std::array<double, 2> world_px(double x, double y) const;

  // Everything that places tiles, as text: part of every tile's input hash.
  std::string key() const;
  nlohmann::json to_json() const;
  static TileScheme from_json(const nlohmann::json& j);  // throws lx::Error on a bad or foreign file
};

// --shard I/N: block i belongs to shard i mod N (0 <= I < N), which spreads
// the dense and the empty parts of a world over every shard.
struct Shard {
  int index = 0, count = 1;
  static Shard parse(std::string_view text);  // throws lx::Error naming the option
  bool owns(size_t item) const { return int(item % size_t(count)) == index; }
  bool whole() const { return count == 1; }
  std::string label() const;  // "2/4"
};

}  // namespace lx::map
