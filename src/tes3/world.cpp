#include "tes3/world.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/strings.h"
#include "formats/esm/landtexture.h"
#include "formats/esm/object.h"
#include "vfs/vfs.h"

namespace lx::tes3 {

std::string MergedCell::label() const {
  if (interior()) return header.name;
  std::string grid = fmt::format("({},{})", header.grid_x, header.grid_y);
  if (!header.name.empty()) return header.name + " " + grid;
  if (!header.region.empty()) return header.region + " " + grid;
  return grid;
}

namespace {

std::string record_key(esm::FourCC type, std::string_view id) {
  return type.str() + ":" + to_lower(id);
}

// The file name part of a plugin's name, for matching MAST entries.
std::string base_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

}  // namespace

World World::merge(std::vector<esm::Plugin> plugins) {
  World w;
  w.plugins_ = std::make_unique<std::vector<esm::Plugin>>(std::move(plugins));
  const auto& ps = *w.plugins_;
  w.ltex_.resize(ps.size());
  for (size_t f = 0; f < ps.size(); ++f) {
    std::vector<int> map;
    for (const esm::Master& m : ps[f].header().masters) {
      int found = -1;
      for (size_t g = 0; g < f; ++g)
        if (iequals(base_name(ps[g].name()), m.name)) found = static_cast<int>(g);
      if (found < 0) {
        w.warnings_.push_back(fmt::format("{}: master '{}' is not loaded before it", ps[f].name(), printable(m.name)));
        w.missing_masters_.emplace_back(ps[f].name(), m.name);
      }
      // The game warns when a master's size differs from the one the plugin
      // was saved against (it may have changed under it); OpenMW loads it
      // all the same. So do we, with a warning.
      else if (m.size != 0 && m.size != ps[found].bytes().size())
        w.warnings_.push_back(fmt::format("{}: master '{}' was {} bytes when this plugin was saved; the loaded file is {}",
                                          ps[f].name(), printable(m.name), m.size, ps[found].bytes().size()));
      map.push_back(found);
    }
    w.master_map_.push_back(std::move(map));
    try {
      w.merge_records(f);
    } catch (const Error& e) {
      w.errors_.push_back(e.what());
    }
  }
  return w;
}

World World::load(const vfs::Vfs& vfs, CodePage encoding) {
  std::vector<esm::Plugin> plugins;
  std::vector<std::string> errors;
  for (const vfs::ContentFile& c : vfs.content()) {
    if (c.path.empty()) {
      errors.push_back(fmt::format("content file '{}' is in no data folder", c.name));
      continue;
    }
    try {
      plugins.push_back(esm::Plugin::open(c.path, encoding));
    } catch (const Error& e) {
      errors.push_back(e.what());
    }
  }
  World w = merge(std::move(plugins));
  w.errors_.insert(w.errors_.begin(), errors.begin(), errors.end());
  return w;
}

RefKey World::ref_key(size_t file, const esm::RefNum& n) {
  // As OpenMW's adjustRefNum (components/esm3/cellref.cpp): a master number
  // within the file's MAST list names the file that created the reference;
  // 0, or one past the list (a faulty editor), means this file made it.
  const auto& masters = master_map_[file];
  if (n.is_local(masters.size())) return {static_cast<uint32_t>(file), n.index};
  int m = masters[n.master - 1];
  // A master that is not loaded: the reference is kept (warned at load) under
  // a key of its own, so that it never collides with this file's references.
  if (m < 0) return {RefKey::missing_master(file, n.master), n.index};
  return {static_cast<uint32_t>(m), n.index};
}

World::CellKey World::key_of(const esm::Cell& c) {
  if (c.interior()) return {true, to_lower(c.name), {0, 0}};
  return {false, {}, {c.grid_x, c.grid_y}};
}

MergedCell& World::cell_for(const CellKey& k) {
  auto it = cells_.find(k);
  if (it != cells_.end()) return it->second;
  MergedCell& c = cells_[k];
  c.header.flags = k.interior ? esm::cell_flags::kInterior : 0;
  c.header.grid_x = k.grid.first;
  c.header.grid_y = k.grid.second;
  return c;
}

void World::merge_records(size_t file) {
  const esm::Plugin& p = (*plugins_)[file];
  for (size_t i = 0; i < p.size(); ++i) {
    esm::RecordView r = p.record(i);
    esm::FourCC type = r.type();
    try {
      if (type == esm::Cell::kType) {
        merge_cell(file, r);
        continue;
      }
      if (type == esm::Land::kType) {
        esm::Land land = p.load<esm::Land>(r);
        if (land.deleted)
          lands_.erase({land.grid_x, land.grid_y});
        else
          lands_[{land.grid_x, land.grid_y}] = MergedLand{std::move(land), file};
        continue;
      }
      if (type == esm::LandTexture::kType) {
        esm::LandTexture t = p.load<esm::LandTexture>(r);
        if (!t.deleted) ltex_[file][t.index] = t.texture;
      }
      if (!r.has_id()) continue;
      std::string key = record_key(type, r.id());
      bool placeable = esm::Object::is_placeable(type);
      if (r.deleted()) {
        records_.erase(key);
        if (placeable) objects_.erase(to_lower(r.id()));
      } else {
        records_[key] = Found{file, r};
        if (placeable) objects_[to_lower(r.id())] = Found{file, r};
      }
    } catch (Error& e) {
      // One bad record is reported; the rest of the file still merges.
      e.set_file(p.name());
      errors_.push_back(e.what());
    }
  }
}

// References merge per cell, as OpenMW's CellStore::loadRefs
// (apps/openmw/mwworld/cellstore.cpp) reads them: every file's block of this
// cell in load order, a reference replacing or deleting the one with the same
// (content file, RefNum) in the same cell only. Editors number references per
// cell (OpenMW-CS does), so one RefNum may stand in several cells and must not
// join them. Only an MVRF takes a reference into another cell:
// Store<Cell>::handleMovedCellRefs (apps/openmw/mwworld/store.cpp) leases it to
// the destination, whose leased references load after its own and win over
// them, and the source cell skips every later block of that RefNum.
void World::merge_cell(size_t file, const esm::RecordView& r) {
  const esm::Plugin& p = (*plugins_)[file];
  esm::Cell cell = p.load<esm::Cell>(r);
  CellKey key = key_of(cell);
  if (cell.deleted) {
    cells_.erase(key);
    return;
  }
  std::vector<esm::CellRef> refs = std::move(cell.refs);
  cell.refs.clear();
  {
    MergedCell& mc = cell_for(key);
    mc.header = std::move(cell);
    mc.header_file = file;
  }
  for (esm::CellRef& ref : refs) {
    RefKey k = ref_key(file, ref.ref_num);
    if (ref.moved) {
      CellKey to = ref.moved->interior ? CellKey{true, to_lower(ref.moved->cell), {0, 0}}
                                       : CellKey{false, {}, {ref.moved->grid_x, ref.moved->grid_y}};
      if (to == key) {  // a move into its own cell is an ordinary block
        ref.moved.reset();
      } else {
        MergedCell& from = cells_.at(key);
        from.moved_away.insert(k);
        from.refs.erase(k);
        MergedCell& dest = cell_for(to);
        dest.leased.insert(k);
        if (ref.deleted)
          dest.refs.erase(k);
        else
          dest.refs[k] = MergedRef{std::move(ref), file, k};
        continue;
      }
    }
    MergedCell& mc = cells_.at(key);
    if (mc.moved_away.count(k) || mc.leased.count(k)) continue;
    if (ref.deleted)
      mc.refs.erase(k);
    else
      mc.refs[k] = MergedRef{std::move(ref), file, k};
  }
}

std::optional<Found> World::find(esm::FourCC type, std::string_view id) const {
  auto it = records_.find(record_key(type, id));
  if (it == records_.end()) return std::nullopt;
  return it->second;
}

std::optional<Found> World::find_object(std::string_view id) const {
  auto it = objects_.find(to_lower(id));
  if (it == objects_.end()) return std::nullopt;
  return it->second;
}

const MergedCell* World::interior(std::string_view name) const {
  auto it = cells_.find(CellKey{true, to_lower(name), {0, 0}});
  return it == cells_.end() ? nullptr : &it->second;
}

const MergedCell* World::exterior(int32_t x, int32_t y) const {
  auto it = cells_.find(CellKey{false, {}, {x, y}});
  return it == cells_.end() ? nullptr : &it->second;
}

std::vector<const MergedCell*> World::cells() const {
  std::vector<const MergedCell*> out;
  out.reserve(cells_.size());
  // CellKey orders exteriors (interior = false) first; list interiors first.
  for (const auto& [k, c] : cells_)
    if (k.interior) out.push_back(&c);
  for (const auto& [k, c] : cells_)
    if (!k.interior) out.push_back(&c);
  return out;
}

const MergedLand* World::land(int32_t x, int32_t y) const {
  auto it = lands_.find({x, y});
  return it == lands_.end() ? nullptr : &it->second;
}

std::optional<std::string> World::land_texture(size_t file, uint16_t v) const {
  if (v == 0 || file >= ltex_.size()) return std::nullopt;
  auto it = ltex_[file].find(static_cast<uint32_t>(v - 1));
  if (it == ltex_[file].end()) return std::nullopt;
  return it->second;
}

}  // namespace lx::tes3
