#include "tes3/content_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <set>
#include <thread>

#include "core/strings.h"
#include "formats/esm/light.h"
#include "formats/esm/object.h"
#include "vfs/vfs.h"

namespace lx::tes3 {

size_t CellCheck::models_missing() const {
  return static_cast<size_t>(std::count_if(models.begin(), models.end(), [](const auto& m) { return !m.present; }));
}

size_t CellCheck::models_broken() const {
  return static_cast<size_t>(
      std::count_if(models.begin(), models.end(), [](const auto& m) { return m.present && !m.error.empty(); }));
}

size_t CellCheck::textures_missing() const {
  return static_cast<size_t>(std::count_if(textures.begin(), textures.end(), [](const auto& t) { return !t.resolved; }));
}

size_t CellCheck::terrain_problems() const {
  return static_cast<size_t>(
      std::count_if(terrain.begin(), terrain.end(), [](const auto& t) { return t.unknown_index || !t.resolved; }));
}

bool ContentCheck::clean() const {
  if (!errors.empty() || !missing_masters.empty()) return false;
  return std::all_of(cells.begin(), cells.end(), [](const CellCheck& c) { return c.clean(); });
}

namespace {

// A cell's references, resolved against the merged records: which model
// each names, without reading any model yet.
struct CellRefs {
  CellCheck check;
  std::map<std::string, size_t> model_refs;  // path -> references
};

CellRefs scan_refs(const World& world, const MergedCell& cell) {
  CellRefs out;
  CellCheck& c = out.check;
  c.label = cell.label();
  c.interior = cell.interior();
  for (const auto& [key, mr] : cell.refs) {
    ++c.references;
    auto base = world.find_object(mr.ref.id);
    if (!base) {
      ++c.unresolved_ids[to_lower(mr.ref.id)];
      continue;
    }
    ++c.resolved;
    const esm::Plugin& plugin = world.plugins()[base->file];
    std::string model;
    if (base->record.type() == esm::Light::kType) {
      ++c.lights;
      model = plugin.load<esm::Light>(base->record).model;
      if (model.empty()) ++c.lights_without_model;
    } else {
      model = plugin.load<esm::Object>(base->record).model;
    }
    if (!model.empty()) ++out.model_refs[vfs::Vfs::resolve_mesh(model)];
  }
  return out;
}

// Reads every model there is once, on several threads; the library keeps
// them. Returns the paths that exist.
std::set<std::string> parse_all(const std::set<std::string>& paths, const vfs::Vfs& vfs, ModelLibrary& models,
                                const CheckOptions& options) {
  std::vector<std::string> todo;
  for (const std::string& p : paths)
    if (vfs.exists(p)) todo.push_back(p);
  std::atomic<size_t> next{0}, done{0};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < todo.size();) {
      models.get(todo[i]);
      size_t d = done.fetch_add(1) + 1;
      if (options.on_model) options.on_model(d, todo.size());
    }
  };
  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<size_t>(threads, todo.size()));
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
  }
  return {todo.begin(), todo.end()};
}

// The terrain's VTEX indices through the LTEX records of the LAND's own
// file, as add_terrain draws them (terrain.cpp).
void check_terrain(const World& world, const vfs::Vfs& vfs, const MergedCell& cell, CellCheck& c) {
  const MergedLand* ml = world.land(cell.header.grid_x, cell.header.grid_y);
  if (!ml || !ml->land.textures_valid()) return;
  c.land = true;
  std::map<uint16_t, size_t> tiles;
  for (uint16_t v : *ml->land.textures) ++tiles[v];
  for (auto [v, n] : tiles) {
    TerrainTextureCheck t;
    t.index = v;
    t.tiles = n;
    std::optional<std::string> name = v ? world.land_texture(ml->file, v) : std::nullopt;
    t.unknown_index = v && !name;
    t.name = name ? *name : "_land_default.dds";
    t.resolved = vfs.resolve_texture(t.name);
    c.terrain.push_back(std::move(t));
  }
}

}  // namespace

ContentCheck check_content(const World& world, const vfs::Vfs& vfs, ModelLibrary& models,
                           std::vector<const MergedCell*> cells, const CheckOptions& options) {
  ContentCheck out;
  out.errors = vfs.errors();
  out.errors.insert(out.errors.end(), world.errors().begin(), world.errors().end());
  out.warnings = vfs.warnings();
  out.warnings.insert(out.warnings.end(), world.warnings().begin(), world.warnings().end());
  out.missing_masters = world.missing_masters();
  if (cells.empty()) cells = world.cells();

  std::vector<CellRefs> scanned;
  std::set<std::string> paths;
  for (const MergedCell* c : cells) {
    scanned.push_back(scan_refs(world, *c));
    for (const auto& [p, n] : scanned.back().model_refs) paths.insert(p);
  }
  const std::set<std::string> present = parse_all(paths, vfs, models, options);
  out.models_read = present.size();

  std::map<std::string, std::optional<std::string>> resolved;  // texture name -> path, looked up once
  for (CellRefs& s : scanned) {
    std::map<std::string, TextureCheck> textures;
    for (const auto& [path, n] : s.model_refs) {
      ModelCheck m;
      m.path = path;
      m.references = n;
      m.present = present.count(path) != 0;
      if (m.present) {
        std::shared_ptr<const ParsedModel> pm = models.get(path);
        m.error = pm->error;
        for (const std::string& t : pm->texture_names) {
          std::string key = normalize_path(t);
          auto [it, fresh] = resolved.try_emplace(key);
          if (fresh) it->second = vfs.resolve_texture(t);
          TextureCheck& tc = textures[key];
          tc.name = key;
          tc.resolved = it->second;
          ++tc.models;
        }
      }
      s.check.models.push_back(std::move(m));
    }
    for (auto& [k, t] : textures) s.check.textures.push_back(std::move(t));
    out.cells.push_back(std::move(s.check));
  }
  for (size_t i = 0; i < cells.size(); ++i)
    if (!cells[i]->interior()) check_terrain(world, vfs, *cells[i], out.cells[i]);
  return out;
}

}  // namespace lx::tes3
