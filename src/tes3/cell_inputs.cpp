#include "tes3/cell_inputs.h"

#include "core/error.h"
#include "core/hash.h"
#include "tes3/content_check.h"
#include "vfs/vfs.h"

namespace lx::tes3 {

namespace {

void add_ref(Hasher& h, const World& world, const MergedRef& m) {
  const esm::CellRef& r = m.ref;
  h.value(m.key.file).value(m.key.index).value(uint64_t(m.file)).text(r.id);
  for (float v : r.pos.pos) h.value(v);
  for (float v : r.pos.rot) h.value(v);
  h.value(r.scale.value_or(1.0f)).value(uint8_t(r.deleted));
  h.text(r.door_dest_cell).value(uint8_t(r.door_dest.has_value()));
  if (auto base = world.find_object(r.id)) {
    h.value(uint64_t(base->file)).bytes(base->record.raw());
  } else {
    h.text("unresolved");
  }
}

void add_land(Hasher& h, const World& world, int32_t x, int32_t y) {
  const MergedLand* ml = world.land(x, y);
  if (!ml) {
    h.text("no land");
    return;
  }
  const esm::Land& l = ml->land;
  h.text("land").value(uint8_t(l.deleted));
  if (l.heights) {
    h.value(l.heights->offset);
    h.bytes({reinterpret_cast<const uint8_t*>(l.heights->deltas.data()), l.heights->deltas.size()});
  }
  h.bytes({reinterpret_cast<const uint8_t*>(l.normals.data()), l.normals.size()});
  h.bytes(l.colors);
  if (l.textures)
    for (uint16_t v : *l.textures) {
      h.value(v);
      if (v > 0) h.text(world.land_texture(ml->file, v).value_or("?"));
    }
}

}  // namespace

std::string InputHasher::file_hash(const std::string& path) {
  if (auto it = files_.find(path); it != files_.end()) return it->second;
  std::string h = "-";
  if (vfs_.exists(path)) {
    try {
      h = hash_hex(hash_bytes(vfs_.read(path).bytes));
    } catch (const Error&) {
      h = "unreadable";
    }
  }
  files_[path] = h;
  return h;
}

void InputHasher::add_cells(Hasher& h, const std::vector<const MergedCell*>& cells, CellCheck* first) {
  for (const MergedCell* c : cells) {
    const esm::Cell& hd = c->header;
    h.text("cell").text(hd.name).text(hd.region).value(hd.flags).value(hd.grid_x).value(hd.grid_y);
    h.value(hd.water_height.value_or(0.0f)).value(uint8_t(hd.water_height.has_value()));
    if (hd.ambient) h.value(hd.ambient->ambient).value(hd.ambient->sunlight).value(hd.ambient->fog).value(hd.ambient->fog_density);
    h.value(uint64_t(c->refs.size()));
    for (const auto& [key, ref] : c->refs) add_ref(h, world_, ref);
  }
  // What the references' models and the terrain resolve to, as lx check sees it.
  CheckOptions opts;
  opts.threads = 1;
  ContentCheck check = check_content(world_, vfs_, models_, cells, opts);
  for (const CellCheck& cc : check.cells) {
    for (const ModelCheck& m : cc.models) h.text(m.path).text(file_hash(m.path));
    for (const TextureCheck& t : cc.textures) {
      h.text(t.name);
      h.text(t.resolved ? *t.resolved + ":" + file_hash(*t.resolved) : "unresolved");
    }
    for (const TerrainTextureCheck& t : cc.terrain)
      h.value(t.index).text(t.resolved ? *t.resolved + ":" + file_hash(*t.resolved) : "unresolved");
  }
  if (first && !check.cells.empty()) *first = std::move(check.cells.front());
}

std::string InputHasher::exterior(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
  Hasher h;
  h.text("lx exterior inputs v1").value(x0).value(y0).value(x1).value(y1);
  std::vector<const MergedCell*> cells;
  for (int32_t y = y0; y <= y1; ++y)
    for (int32_t x = x0; x <= x1; ++x) {
      add_land(h, world_, x, y);
      if (const MergedCell* c = world_.exterior(x, y)) cells.push_back(c);
    }
  add_cells(h, cells);
  return h.hex();
}

std::string InputHasher::cell(const MergedCell& c, CellCheck* check) {
  Hasher h;
  h.text("lx cell inputs v1");
  if (!c.interior()) add_land(h, world_, c.header.grid_x, c.header.grid_y);
  add_cells(h, {&c}, check);
  return h.hex();
}

}  // namespace lx::tes3
