#include "map/scheme.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace lx::map {

namespace {

int32_t floor_div(int32_t a, int32_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

}  // namespace

TileScheme TileScheme::make(std::span<const Grid> cells, int px_per_cell) {
  if (cells.empty()) throw Error("the map has no exterior cell with land or references");
  if (px_per_cell < 16 || px_per_cell > 4096 || (px_per_cell & (px_per_cell - 1)))
    throw Error(fmt::format("--px-per-cell {}: expected a power of two from 16 to 4096", px_per_cell));
  TileScheme s;
  s.px_per_cell = px_per_cell;
  s.cells_per_block = std::max(1, kTileSize / px_per_cell);
  s.tiles_per_block = std::max(1, px_per_cell / kTileSize);
  s.bx_min = s.by_min = INT32_MAX;
  s.bx_max = s.by_max = INT32_MIN;
  for (Grid g : cells) {
    int32_t bx = floor_div(g.x, s.cells_per_block), by = floor_div(g.y, s.cells_per_block);
    s.bx_min = std::min(s.bx_min, bx), s.bx_max = std::max(s.bx_max, bx);
    s.by_min = std::min(s.by_min, by), s.by_max = std::max(s.by_max, by);
  }
  int64_t across = int64_t(std::max(s.block_cols(), s.block_rows())) * s.tiles_per_block;
  while ((int64_t(1) << s.max_zoom) < across) ++s.max_zoom;
  return s;
}

Block TileScheme::block(size_t index) const {
  Block b;
  b.col = int(index % size_t(block_cols()));
  b.row = int(index / size_t(block_cols()));
  b.bx = bx_min + b.col;
  b.by = by_max - b.row;
  return b;
}

Block TileScheme::block_of(Grid cell) const {
  Block b;
  b.bx = floor_div(cell.x, cells_per_block);
  b.by = floor_div(cell.y, cells_per_block);
  b.col = b.bx - bx_min;
  b.row = by_max - b.by;
  return b;
}

int TileScheme::tiles_x(int zoom) const {
  int64_t full = int64_t(block_cols()) * tiles_per_block;
  int64_t step = int64_t(1) << (max_zoom - zoom);
  return int((full + step - 1) / step);
}

int TileScheme::tiles_y(int zoom) const {
  int64_t full = int64_t(block_rows()) * tiles_per_block;
  int64_t step = int64_t(1) << (max_zoom - zoom);
  return int((full + step - 1) / step);
}

std::array<int64_t, 4> TileScheme::cell_rect(Grid cell) const {
  int64_t left = (int64_t(cell.x) - int64_t(bx_min) * cells_per_block) * px_per_cell;
  int64_t top = ((int64_t(by_max) + 1) * cells_per_block - 1 - cell.y) * px_per_cell;
  return {left, top, left + px_per_cell, top + px_per_cell};
}

std::array<double, 2> TileScheme::world_px(double x, double y) const {
  return {(x / kCellUnits - double(bx_min) * cells_per_block) * px_per_cell,
          ((double(by_max) + 1) * cells_per_block - y / kCellUnits) * px_per_cell};
}

std::string TileScheme::key() const {
  return fmt::format("px{} blocks {}..{} x {}..{} zoom {}", px_per_cell, bx_min, bx_max, by_min, by_max, max_zoom);
}

nlohmann::json TileScheme::to_json() const {
  return {{"format", "lxengine-map-scheme"}, {"version", 1},          {"px_per_cell", px_per_cell},
          {"blocks", {bx_min, bx_max, by_min, by_max}},               {"max_zoom", max_zoom}};
}

TileScheme TileScheme::from_json(const nlohmann::json& j) {
  if (!j.is_object() || j.value("format", "") != "lxengine-map-scheme" || j.value("version", 0) != 1)
    throw Error("not an lxengine map scheme (format lxengine-map-scheme, version 1)");
  try {
    TileScheme s;
    s.px_per_cell = j.at("px_per_cell").get<int>();
    if (s.px_per_cell < 16 || s.px_per_cell > 4096 || (s.px_per_cell & (s.px_per_cell - 1)))
      throw Error(fmt::format("px_per_cell {} is not a power of two from 16 to 4096", s.px_per_cell));
    s.cells_per_block = std::max(1, kTileSize / s.px_per_cell);
    s.tiles_per_block = std::max(1, s.px_per_cell / kTileSize);
    const auto& b = j.at("blocks");
    s.bx_min = b.at(0), s.bx_max = b.at(1), s.by_min = b.at(2), s.by_max = b.at(3);
    s.max_zoom = j.at("max_zoom").get<int>();
    if (s.bx_max < s.bx_min || s.by_max < s.by_min || s.max_zoom < 0 || s.max_zoom > 30)
      throw Error("block ranges or zoom out of range");
    TileScheme check = s;
    check.max_zoom = 0;
    int64_t across = int64_t(std::max(s.block_cols(), s.block_rows())) * s.tiles_per_block;
    while ((int64_t(1) << check.max_zoom) < across) ++check.max_zoom;
    if (check.max_zoom != s.max_zoom) throw Error("max_zoom does not fit the block ranges");
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("map scheme: {}", e.what()));
  }
}

Shard Shard::parse(std::string_view text) {
  Shard s;
  size_t slash = text.find('/');
  auto num = [](std::string_view t, int& v) {
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && p == t.data() + t.size();
  };
  if (slash == std::string_view::npos || !num(text.substr(0, slash), s.index) || !num(text.substr(slash + 1), s.count) ||
      s.count < 1 || s.index < 0 || s.index >= s.count)
    throw Error(fmt::format("--shard '{}': expected I/N with 0 <= I < N (e.g. 0/4)", text));
  return s;
}

std::string Shard::label() const { return fmt::format("{}/{}", index, count); }

}  // namespace lx::map
