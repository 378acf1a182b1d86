#include "lx/map_site.h"

#include <chrono>

#include <fmt/format.h>

#include "core/error.h"
#include "core/hash.h"
#include "core/mapped_file.h"
#include "core/progress.h"
#include "core/safe_path.h"
#include "lx/map_render.h"
#include "lx/web_assets.h"
#include "map/scheme.h"

namespace lx::cli {

namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& p, const std::string& text) {
  write_file(p, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

nlohmann::json read_json(const fs::path& p) {
  std::vector<uint8_t> bytes = read_file(p);
  try {
    return nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: not JSON: {}", p.string(), e.what()));
  }
}

}  // namespace

nlohmann::json MergeStats::to_json() const {
  return {{"blocks", blocks},
          {"cells", cells},
          {"max_zoom", max_zoom},
          {"coarse_tiles_written", pyramid.written},
          {"coarse_tiles_unchanged", pyramid.skipped},
          {"viewer", viewer},
          {"seconds", seconds}};
}

MergeStats merge_map(const fs::path& root, Context& ctx) {
  auto t0 = std::chrono::steady_clock::now();
  fs::path scheme_file = root / "state" / "scheme.json";
  if (!fs::exists(scheme_file))
    throw Error(fmt::format("{}: no map here ({} is missing): run lx map --out {} (or its shards) first", root.string(),
                            scheme_file.string(), root.string()));
  map::TileScheme scheme;
  try {
    scheme = map::TileScheme::from_json(read_json(scheme_file));
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", scheme_file.string(), e.what()));
  }

  // Every block's stamp, from whichever shard wrote it.
  MergeStats st;
  st.max_zoom = scheme.max_zoom;
  st.blocks = scheme.block_count();
  const int t = scheme.tiles_per_block;
  map::TileKeys full;
  nlohmann::json cells = nlohmann::json::array();
  size_t unfinished = 0;
  std::string first_unfinished;
  for (size_t i = 0; i < scheme.block_count(); ++i) {
    map::Block b = scheme.block(i);
    fs::path p = root / "state" / "blocks" / fmt::format("{}_{}.json", b.bx, b.by);
    nlohmann::json s;
    bool ok = fs::exists(p);
    if (ok) {
      try {
        s = read_json(p);
        ok = s.value("scheme", "") == scheme.key() && s.contains("hash") && s.contains("cells");
      } catch (const Error&) {
        ok = false;
      }
    }
    if (!ok) {
      if (!unfinished++) first_unfinished = fmt::format("block {},{} (item {})", b.bx, b.by, i);
      continue;
    }
    std::string key = s["hash"].get<std::string>();
    for (int j = 0; j < t; ++j)
      for (int k = 0; k < t; ++k) {
        Hasher h;
        h.text(key).value(k).value(j);
        full[{b.col * t + k, b.row * t + j}] = h.hex();
      }
    for (auto& c : s["cells"]) cells.push_back(c);
  }
  if (unfinished)
    throw Error(fmt::format("{}: {} of {} blocks are not finished, the first {}: run every shard "
                            "(lx map --shard I/N) to the end before lx map --merge",
                            root.string(), unfinished, scheme.block_count(), first_unfinished));
  std::sort(cells.begin(), cells.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return std::pair(a["grid"][1].get<int>(), a["grid"][0].get<int>()) <
           std::pair(b["grid"][1].get<int>(), b["grid"][0].get<int>());
  });
  st.cells = cells.size();

  // The coarser zoom levels, skipping tiles whose children did not change.
  fs::path pyramid_file = root / "state" / "pyramid.json";
  std::map<std::string, std::string> state;
  if (fs::exists(pyramid_file)) {
    try {
      state = read_json(pyramid_file).get<std::map<std::string, std::string>>();
    } catch (const std::exception&) {
      state.clear();  // rebuilt from scratch
    }
  }
  size_t coarse = 0;
  for (int z = 0; z < scheme.max_zoom; ++z) coarse += size_t(scheme.tiles_x(z)) * size_t(scheme.tiles_y(z));
  Progress bar("map zoom levels", coarse);
  st.pyramid = map::build_pyramid(root, scheme, full, state, [&] { bar.advance(); });
  bar.finish();
  write_text(pyramid_file, nlohmann::json(state).dump(1) + "\n");

  const int k = scheme.cells_per_block;
  nlohmann::json m = {{"format", "lxengine-map"},
                      {"version", 1},
                      {"tile_size", map::kTileSize},
                      {"px_per_cell", scheme.px_per_cell},
                      {"min_zoom", 0},
                      {"max_zoom", scheme.max_zoom},
                      {"size", {scheme.width_px(), scheme.height_px()}},
                      {"grid",
                       {{"x_min", scheme.bx_min * k},
                        {"x_max", (scheme.bx_max + 1) * k - 1},
                        {"y_min", scheme.by_min * k},
                        {"y_max", (scheme.by_max + 1) * k - 1}}},
                      {"cell_units", map::kCellUnits},
                      {"light", kMapLight},
                      {"cells", cells}};
  std::string text = m.dump(1);
  write_text(root / "map.json", text + "\n");
  write_text(root / "map-data.js", "window.LX_MAP = " + text + ";\n");

  std::span<const WebAsset> assets = web_assets();
  for (const WebAsset& a : assets) {
    fs::path p = safe_join(root, a.name);
    fs::create_directories(p.parent_path());
    write_file(p, std::span(a.data, a.size));
  }
  st.viewer = !assets.empty();
  if (!st.viewer) ctx.warn("lx map: this lx was built without Leaflet (run make deps, then rebuild): no index.html");
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

}  // namespace lx::cli
