// Tiles: cut from a block's render, and the coarser zoom levels made from
// the finer ones by 2x2 averaging, down to the one tile of zoom 0. Every
// tile inside the map's rectangle is written, transparent where there is
// nothing, so that a map viewer's requests never fail.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "formats/image/image.h"
#include "map/scheme.h"

namespace lx::map {

// root/tiles/Z/X/Y.png
std::filesystem::path tile_path(const std::filesystem::path& root, int zoom, int x, int y);

// The 256x256 tile at tile offset (i, j) of a block's render (block_px on a
// side, rows top to bottom).
image::Image cut_tile(const image::Image& block, int i, int j);

// The coarser tile over four finer ones, in the order (0,0), (1,0), (0,1),
// (1,1) (x then y); a null child is transparent. Each output pixel is the
// mean of a 2x2 box: alpha is averaged, colour weighted by alpha, so the
// edge of the world fades out rather than darkening.
image::Image downsample(const image::Image* children[4]);

// A tile's input key for each tile of a zoom level, by (x, y).
using TileKeys = std::map<std::pair<int, int>, std::string>;

struct PyramidStats {
  size_t written = 0, skipped = 0;
};

// Zoom levels max_zoom - 1 down to 0 under root/tiles, from the full zoom's
// tiles (already written) and their keys. A coarse tile's key hashes its
// children's; one whose key equals state["Z/X/Y"] and whose file exists is
// left as it is. `state` is updated to the new keys (the caller saves it).
// `on_tile` is called once per coarse tile, written or skipped.
PyramidStats build_pyramid(const std::filesystem::path& root, const TileScheme& scheme, const TileKeys& full,
                           std::map<std::string, std::string>& state, const std::function<void()>& on_tile = {});

}  // namespace lx::map
