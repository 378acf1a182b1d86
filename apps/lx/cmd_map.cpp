// lx map [data options] --out DIR [--px-per-cell P] [--renderer raster|trace] [--shard I/N]
// lx map --merge DIR
//
// Every exterior cell with LAND or references, from straight above, cut
// into slippy-map tiles (map/scheme.h), with map.json and a Leaflet viewer
// (map_site.cpp). A shard renders its blocks and writes, per block, its
// tiles and then a stamp (DIR/state/blocks/BX_BY.json) holding the hash of
// everything the block's picture depends on; a rerun skips a block whose
// stamp matches and whose tiles are there, so a killed or requeued shard
// loses at most the tile it was writing (tiles are written to a temporary
// name and renamed). --merge (or a run without --shard) then makes the
// coarser zoom levels, map.json and index.html from the stamps.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "core/error.h"
#include "core/hash.h"
#include "core/mapped_file.h"
#include "core/shared_write.h"
#include "core/progress.h"
#include "formats/esm/light.h"
#include "formats/image/raster_writer.h"
#include "lx/cli.h"
#include "lx/map_render.h"
#include "lx/map_site.h"
#include "lx/world_loader.h"
#include "map/scheme.h"
#include "map/tiles.h"
#include "tes3/cell_builder.h"
#include "tes3/cell_inputs.h"
#include "tes3/models.h"

namespace lx::cli {

namespace {

namespace fs = std::filesystem;

struct MapArgs {
  DataOptions data;
  std::string out, merge, shard;
  int px_per_cell = 256;
  RenderChoices render;
  bool json = false;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Test hook: LX_MAP_KILL_AFTER_TILES=N kills the process with SIGKILL in the
// middle of writing tile N + 1 (half of its bytes in the temporary file),
// as a scheduler's kill or a lost node would.
std::optional<long> kill_after() {
  const char* v = std::getenv("LX_MAP_KILL_AFTER_TILES");
  if (!v || !*v) return std::nullopt;
  return std::strtol(v, nullptr, 10);
}

void write_tile(const fs::path& path, const image::Image& tile, size_t& written) {
  std::vector<uint8_t> png = image::encode_png(tile);
  fs::create_directories(path.parent_path());
  static const std::optional<long> kill = kill_after();
  if (kill && long(written) >= *kill) {
    std::ofstream tmp(path.string() + ".lxtmp", std::ios::binary);  // write_file's temporary name
    tmp.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size() / 2));
    tmp.flush();
    std::raise(SIGKILL);
  }
  write_file(path, png);
  ++written;
}

fs::path stamp_path(const fs::path& root, const map::Block& b) {
  return root / "state" / "blocks" / fmt::format("{}_{}.json", b.bx, b.by);
}

// The cells of the map: exteriors with LAND or at least one reference.
std::vector<map::Grid> map_cells(const tes3::World& w) {
  std::vector<map::Grid> cells;
  for (const tes3::MergedCell* c : w.cells())
    if (!c->interior() && (!c->refs.empty() || w.land(c->header.grid_x, c->header.grid_y)))
      cells.push_back({c->header.grid_x, c->header.grid_y});
  return cells;
}

// What map.json says of one cell.
nlohmann::json cell_entry(const tes3::MergedCell& c, const LoadedWorld& lw, const map::TileScheme& scheme) {
  const tes3::World& w = *lw.world;
  map::Grid g{c.header.grid_x, c.header.grid_y};
  size_t lights = 0;
  nlohmann::json doors = nlohmann::json::array();
  for (const auto& [key, r] : c.refs) {
    auto base = w.find_object(r.ref.id);
    if (!base) continue;
    if (base->record.type() == esm::Light::kType) ++lights;
    // A door whose destination is an interior (DNAM); doors between
    // exteriors carry DODT alone.
    if (base->record.type() == esm::FourCC("DOOR") && r.ref.door_dest && !r.ref.door_dest_cell.empty()) {
      auto px = scheme.world_px(r.ref.pos.pos[0], r.ref.pos.pos[1]);
      doors.push_back({{"id", to_utf8(r.ref.id, lw.encoding)},
                       {"to", to_utf8(r.ref.door_dest_cell, lw.encoding)},
                       {"px", {px[0], px[1]}}});
    }
  }
  nlohmann::json j;
  j["grid"] = {g.x, g.y};
  j["label"] = to_utf8(c.label(), lw.encoding);
  j["name"] = to_utf8(c.header.name, lw.encoding);
  j["region"] = to_utf8(c.header.region, lw.encoding);
  j["references"] = c.refs.size();
  j["lights"] = lights;
  j["land"] = w.land(g.x, g.y) != nullptr;
  auto r = scheme.cell_rect(g);
  j["rect"] = {r[0], r[1], r[2], r[3]};
  j["command"] = fmt::format("lx render --cell {},{} --view top --out cell_{}_{}.png", g.x, g.y, g.x, g.y);
  j["doors"] = std::move(doors);
  return j;
}

struct ShardStats {
  size_t blocks = 0, rendered = 0, skipped = 0, empty = 0, failed = 0, cells = 0, tiles = 0;
  double seconds = 0;
};

ShardStats render_shard(const MapArgs& a, const map::Shard& shard, const fs::path& root, Context& ctx,
                        nlohmann::json& scheme_json) {
  auto t0 = std::chrono::steady_clock::now();
  LoadedWorld lw = load_world(a.data, ctx);
  const tes3::World& w = *lw.world;
  std::vector<map::Grid> cells = map_cells(w);
  map::TileScheme scheme = map::TileScheme::make(cells, a.px_per_cell);
  scheme_json = scheme.to_json();
  fs::create_directories(root / "state" / "blocks");
  std::string scheme_text = scheme_json.dump(1) + "\n";
  // Every shard writes the same scheme, perhaps at the same moment.
  write_file_shared(root / "state" / "scheme.json",
                    std::span(reinterpret_cast<const uint8_t*>(scheme_text.data()), scheme_text.size()));

  std::map<map::Grid, const tes3::MergedCell*> by_grid;
  for (const tes3::MergedCell* c : w.cells())
    if (!c->interior()) by_grid[{c->header.grid_x, c->header.grid_y}] = c;
  std::set<map::Grid> content(cells.begin(), cells.end());

  BlockRenderer renderer(a.render);
  tes3::ModelLibrary library(*lw.vfs);
  tes3::InputHasher inputs(w, *lw.vfs, library);
  const int k = scheme.cells_per_block, t = scheme.tiles_per_block;
  std::vector<size_t> mine;
  for (size_t i = 0; i < scheme.block_count(); ++i)
    if (shard.owns(i)) mine.push_back(i);

  ShardStats st;
  st.blocks = mine.size();
  size_t tiles_written = 0;
  Progress bar(fmt::format("map {}", shard.label()), mine.size());
  for (size_t n = 0; n < mine.size(); ++n) {
    map::Block b = scheme.block(mine[n]);
    map::Grid first = scheme.block_first_cell(b);
    std::vector<const tes3::MergedCell*> block_cells;
    nlohmann::json entries = nlohmann::json::array();
    for (int dy = 0; dy < k; ++dy)
      for (int dx = 0; dx < k; ++dx) {
        map::Grid g{first.x + dx, first.y + dy};
        if (!content.count(g)) continue;
        if (auto it = by_grid.find(g); it != by_grid.end()) {
          block_cells.push_back(it->second);
          entries.push_back(cell_entry(*it->second, lw, scheme));
        }
      }
    // The scene is the block's ground and the objects of the block and of a
    // ring of cells around it, so that an object that crosses a cell edge
    // is drawn on both sides of it and no seam shows; the camera frames
    // the block alone.
    tes3::CellSpec spec;
    spec.grid = {{first.x, first.y}};
    tes3::BuildOptions bo;
    bo.terrain = tes3::GridRange{first.x, first.y, first.x + k - 1, first.y + k - 1};
    bo.cells = tes3::GridRange{first.x - 1, first.y - 1, first.x + k, first.y + k};
    Hasher h;
    h.text("lx map block v1").text(LX_VERSION).text(scheme.key()).text(renderer.key()).value(b.bx).value(b.by);
    if (block_cells.empty())
      h.text("empty");
    else
      h.text(inputs.exterior(bo.cells->x0, bo.cells->y0, bo.cells->x1, bo.cells->y1));
    std::string key = h.hex();

    fs::path stamp = stamp_path(root, b);
    bool done = false;
    if (fs::exists(stamp)) {
      try {
        nlohmann::json s = nlohmann::json::parse(read_file(stamp));
        done = s.value("hash", "") == key;
      } catch (const std::exception&) {
        done = false;  // a stamp cut short: the block is redone
      }
      for (int j = 0; j < t && done; ++j)
        for (int i = 0; i < t && done; ++i)
          done = fs::exists(map::tile_path(root, scheme.max_zoom, b.col * t + i, b.row * t + j));
    }
    if (done) {
      ++st.skipped;
    } else {
      image::Image picture(uint32_t(scheme.block_px()), uint32_t(scheme.block_px()));  // transparent
      std::string error;
      if (!block_cells.empty()) {
        try {
          tes3::BuildReport report;
          scene::Scene s = tes3::build_cell(w, *lw.vfs, library, spec, bo, report);
          picture = renderer.render(s, scheme, b, ctx);
          ++st.rendered;
        } catch (const Error& e) {
          // One block that cannot be built or drawn does not stop the map:
          // it stays transparent, is named in map.json, and a rerun tries
          // it again (its stamp holds no hash of its inputs).
          error = e.what();
          ctx.warn(fmt::format("lx map: block {},{}: {}", b.bx, b.by, error));
          ctx.status = 1;
          ++st.failed;
          for (auto& c : entries) c["error"] = error;
        }
      } else {
        ++st.empty;
      }
      for (int j = 0; j < t; ++j)
        for (int i = 0; i < t; ++i) {
          write_tile(map::tile_path(root, scheme.max_zoom, b.col * t + i, b.row * t + j), map::cut_tile(picture, i, j),
                     tiles_written);
          ++st.tiles;
        }
      nlohmann::json s = {
          {"hash", error.empty() ? key : "failed"}, {"block", {b.bx, b.by}}, {"scheme", scheme.key()}, {"cells", entries}};
      std::string text = s.dump(1) + "\n";
      write_file(stamp, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
    }
    st.cells += block_cells.size();
    bar.advance();
    double secs = seconds_since(t0);
    double rate = secs > 0 ? double(st.cells) / secs : 0.0;
    size_t left = mine.size() - n - 1;
    bar.set_status(fmt::format("{} cells, {:.1f} cells/s, {:.0f} s left", st.cells, rate,
                               secs / double(n + 1) * double(left)));
  }
  bar.finish();
  st.seconds = seconds_since(t0);
  return st;
}

void run_map(MapArgs& a, Context& ctx) {
  if (!a.merge.empty()) {
    if (!a.out.empty() && fs::path(a.out) != fs::path(a.merge))
      throw Error("lx map: --merge DIR and --out name two folders; give one");
    if (!a.shard.empty()) throw Error("lx map: --merge and --shard go apart (merge after every shard)");
    MergeStats m = merge_map(a.merge, ctx);
    nlohmann::json j = m.to_json();
    if (a.json) return ctx.print_json(j);
    ctx.out << fmt::format("{}: {} cells, zoom 0..{}, {} coarse tiles written, {} unchanged{}\n", a.merge, m.cells,
                           m.max_zoom, m.pyramid.written, m.pyramid.skipped,
                           m.viewer ? "; open index.html" : "; no viewer (lx was built without Leaflet)");
    return;
  }
  if (a.out.empty()) throw Error("lx map: --out DIR is required (or --merge DIR)");
  map::Shard shard = a.shard.empty() ? map::Shard{} : map::Shard::parse(a.shard);
  fs::path root(a.out);
  nlohmann::json scheme;
  ShardStats st = render_shard(a, shard, root, ctx, scheme);
  nlohmann::json j = {{"out", a.out},
                      {"shard", shard.label()},
                      {"blocks", st.blocks},
                      {"rendered", st.rendered},
                      {"skipped", st.skipped},
                      {"empty", st.empty},
                      {"failed", st.failed},
                      {"cells", st.cells},
                      {"tiles_written", st.tiles},
                      {"seconds", st.seconds},
                      {"cells_per_second", st.seconds > 0 ? double(st.cells) / st.seconds : 0.0},
                      {"scheme", scheme}};
  std::optional<MergeStats> merged;
  if (a.shard.empty()) {
    merged = merge_map(root, ctx);
    j["merge"] = merged->to_json();
  }
  if (a.json) return ctx.print_json(j);
  ctx.out << fmt::format("{}: shard {}: {} blocks ({} cells): {} rendered, {} unchanged, {} empty, in {:.1f} s\n", a.out,
                         shard.label(), st.blocks, st.cells, st.rendered, st.skipped, st.empty, st.seconds);
  if (merged)
    ctx.out << fmt::format("{}: zoom 0..{}, {} coarse tiles written, {} unchanged{}\n", a.out, merged->max_zoom,
                           merged->pyramid.written, merged->pyramid.skipped,
                           merged->viewer ? "; open index.html" : "; no viewer (lx was built without Leaflet)");
  else
    ctx.out << fmt::format("then, once every shard is done: lx map --merge {}\n", a.out);
}

}  // namespace

void add_map(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("map", "Render every exterior cell from above into a slippy map with a web viewer");
  auto a = std::make_shared<MapArgs>();
  add_data_options(cmd, a->data);
  cmd->add_option("-o,--out", a->out, "Output folder (tiles/, map.json, index.html)");
  cmd->add_option("--merge", a->merge, "Only build the coarser zoom levels, map.json and index.html of DIR, after its shards");
  cmd->add_option("--shard", a->shard, "Render only share I of N (0 <= I < N), e.g. 0/4; then lx map --merge DIR");
  cmd->add_option("--px-per-cell", a->px_per_cell, "Pixels per cell side at the full zoom (a power of two, 16 to 4096)");
  cmd->add_option("--renderer", a->render.renderer, "raster (OpenGL) or trace (the CPU ray tracer)")
      ->check(CLI::IsMember({"raster", "trace"}));
  auto* r = "Rasterizer";
  cmd->add_option("--msaa", a->render.msaa, "Samples per pixel")->check(CLI::Range(1, 64))->group(r);
  auto* tr = "Ray tracer";
  cmd->add_option("--spp", a->render.spp, "Pixel samples")->check(CLI::Range(1, 65536))->group(tr);
  cmd->add_option("--shadows", a->render.shadows, "none, hard or soft")->group(tr);
  cmd->add_option("--seed", a->render.seed, "Sample seed")->group(tr);
  cmd->add_option("--threads", a->render.threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024))->group(tr);
  cmd->add_flag("--json", a->json, "Print a summary as JSON");
  cmd->footer(
      "Examples:\n"
      "  lx map --openmw-cfg ~/.config/openmw/openmw.cfg --out map     (then open map/index.html)\n"
      "  lx map --openmw-cfg openmw.cfg --out map --shard 0/4   ... --shard 3/4, then lx map --merge map");
  cmd->callback([&ctx, a] { run_map(*a, ctx); });
}

}  // namespace lx::cli
