// The part of lx map that runs once every shard is done (lx map --merge):
// the coarser zoom levels, map.json (and map-data.js, the same data as a
// script so that index.html works straight from the folder, where browsers
// refuse fetch()), and the viewer with Leaflet (web_assets.h).
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "lx/cli.h"
#include "map/tiles.h"

namespace lx::cli {

struct MergeStats {
  size_t blocks = 0, cells = 0;
  int max_zoom = 0;
  map::PyramidStats pyramid;
  bool viewer = false;  // index.html written
  double seconds = 0;
  nlohmann::json to_json() const;
};

// Throws lx::Error naming the folder when it holds no map, or naming the
// first unfinished block when a shard has not finished.
MergeStats merge_map(const std::filesystem::path& root, Context& ctx);

}  // namespace lx::cli
