#include "map/tiles.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/hash.h"
#include "core/mapped_file.h"
#include "formats/image/raster_reader.h"
#include "formats/image/raster_writer.h"

namespace lx::map {

std::filesystem::path tile_path(const std::filesystem::path& root, int zoom, int x, int y) {
  return root / "tiles" / std::to_string(zoom) / std::to_string(x) / (std::to_string(y) + ".png");
}

image::Image cut_tile(const image::Image& block, int i, int j) {
  image::Image t(kTileSize, kTileSize);
  uint32_t x0 = uint32_t(i) * kTileSize, y0 = uint32_t(j) * kTileSize;
  if (x0 + kTileSize > block.width || y0 + kTileSize > block.height)
    throw Error(fmt::format("tile ({}, {}) lies outside a {}x{} block", i, j, block.width, block.height));
  for (uint32_t y = 0; y < kTileSize; ++y)
    std::copy_n(block.at(x0, y0 + y), t.row_bytes(), t.row(y));
  return t;
}

image::Image downsample(const image::Image* children[4]) {
  constexpr uint32_t half = kTileSize / 2;
  image::Image out(kTileSize, kTileSize);
  for (int c = 0; c < 4; ++c) {
    const image::Image* in = children[c];
    if (!in) continue;
    if (in->width != kTileSize || in->height != kTileSize)
      throw Error(fmt::format("a {}x{} tile: tiles are {}x{}", in->width, in->height, kTileSize, kTileSize));
    uint32_t ox = (c & 1) * half, oy = (c >> 1) * half;
    for (uint32_t y = 0; y < half; ++y)
      for (uint32_t x = 0; x < half; ++x) {
        const uint8_t* p[4] = {in->at(2 * x, 2 * y), in->at(2 * x + 1, 2 * y), in->at(2 * x, 2 * y + 1),
                               in->at(2 * x + 1, 2 * y + 1)};
        uint32_t a = p[0][3] + p[1][3] + p[2][3] + p[3][3];
        uint8_t* o = out.at(ox + x, oy + y);
        o[3] = uint8_t((a + 2) / 4);
        if (a == 0) continue;
        for (int k = 0; k < 3; ++k) {
          uint32_t sum = p[0][k] * p[0][3] + p[1][k] * p[1][3] + p[2][k] * p[2][3] + p[3][k] * p[3][3];
          o[k] = uint8_t((sum + a / 2) / a);
        }
      }
  }
  return out;
}

PyramidStats build_pyramid(const std::filesystem::path& root, const TileScheme& scheme, const TileKeys& full,
                           std::map<std::string, std::string>& state, const std::function<void()>& on_tile) {
  PyramidStats stats;
  TileKeys finer = full;
  for (int z = scheme.max_zoom - 1; z >= 0; --z) {
    TileKeys keys;
    for (int y = 0; y < scheme.tiles_y(z); ++y)
      for (int x = 0; x < scheme.tiles_x(z); ++x) {
        Hasher h;
        h.text("lx map tile v1").value(z).value(x).value(y);
        for (int c = 0; c < 4; ++c) {
          auto it = finer.find({2 * x + (c & 1), 2 * y + (c >> 1)});
          h.text(it == finer.end() ? "-" : it->second);
        }
        std::string key = h.hex();
        keys[{x, y}] = key;
        std::string name = fmt::format("{}/{}/{}", z, x, y);
        std::filesystem::path out = tile_path(root, z, x, y);
        if (auto s = state.find(name); s != state.end() && s->second == key && std::filesystem::exists(out)) {
          ++stats.skipped;
          if (on_tile) on_tile();
          continue;
        }
        image::Image kids[4];
        const image::Image* ptr[4] = {};
        for (int c = 0; c < 4; ++c) {
          int cx = 2 * x + (c & 1), cy = 2 * y + (c >> 1);
          if (!finer.count({cx, cy})) continue;
          std::filesystem::path p = tile_path(root, z + 1, cx, cy);
          std::vector<uint8_t> bytes = read_file(p);
          kids[c] = image::decode_png(bytes, p.string());
          ptr[c] = &kids[c];
        }
        image::Image tile = downsample(ptr);
        std::filesystem::create_directories(out.parent_path());
        write_file(out, image::encode_png(tile));
        state[name] = key;
        ++stats.written;
        if (on_tile) on_tile();
      }
    finer = std::move(keys);
  }
  return stats;
}

}  // namespace lx::map
