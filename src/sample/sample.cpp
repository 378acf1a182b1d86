#include "sample/sample.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "formats/bsa/writer.h"
#include "sample/exterior.h"
#include "sample/interiors.h"
#include "sample/models.h"
#include "sample/patch.h"
#include "sample/plugin_build.h"
#include "sample/records.h"
#include "sample/textures.h"

namespace lx::sample {

namespace {

struct LightIds {
  std::set<std::string> all, off;
  bool is_light(const std::string& id) const { return all.count(id) > 0; }
};

LightIds light_ids() {
  LightIds ids;
  std::vector<esm::Light> lights = light_records();
  lights.push_back(new_patch_light_record());
  for (const esm::Light& l : lights) {
    ids.all.insert(l.id);
    if (l.has(esm::light_flags::kOffByDefault)) ids.off.insert(l.id);
  }
  return ids;
}

CellManifest describe(const esm::Cell& c, bool has_land, const LightIds& lights) {
  CellManifest m;
  m.name = c.name;
  m.interior = c.interior();
  m.grid_x = c.grid_x;
  m.grid_y = c.grid_y;
  m.has_land = has_land;
  m.refs = c.refs.size();
  for (const esm::CellRef& r : c.refs) {
    if (!lights.is_light(r.id)) continue;
    ++m.lights;
    if (!lights.off.count(r.id)) ++m.lights_on;
  }
  m.refs_after_patch = m.refs;
  m.lights_after_patch = m.lights;
  return m;
}

std::vector<uint8_t> pack_archive(Manifest& manifest) {
  std::vector<ModelFile> models = make_models();
  std::vector<TextureFile> textures = make_textures();
  std::vector<bsa::PackEntry> entries;
  for (const ModelFile& m : models) {
    entries.push_back({m.path, m.nif});
    manifest.models.push_back(m.path);
  }
  for (const TextureFile& t : textures) {
    entries.push_back({t.path, t.dds});
    manifest.textures.push_back(t.path);
  }
  std::sort(manifest.models.begin(), manifest.models.end());
  std::sort(manifest.textures.begin(), manifest.textures.end());
  return bsa::pack(entries);
}

}  // namespace

const CellManifest* Manifest::cell(std::string_view interior_name) const {
  for (const CellManifest& c : cells)
    if (c.interior && c.name == interior_name) return &c;
  return nullptr;
}

const CellManifest* Manifest::exterior(int x, int y) const {
  for (const CellManifest& c : cells)
    if (!c.interior && c.grid_x == x && c.grid_y == y) return &c;
  return nullptr;
}

const FileManifest* Manifest::file(std::string_view name) const {
  for (const FileManifest& f : files)
    if (f.name == name) return &f;
  return nullptr;
}

const GeneratedFile* Generated::file(std::string_view name) const {
  for (const GeneratedFile& f : files)
    if (f.name == name) return &f;
  return nullptr;
}

Generated generate() {
  auto start = std::chrono::steady_clock::now();
  Generated g;
  Manifest& m = g.manifest;
  const LightIds lights = light_ids();

  std::vector<uint8_t> archive = pack_archive(m);

  // The master, in the Construction Set's record order: GLOB, REGN, LTEX,
  // STAT, MISC, CONT, LIGH, then the cells (each exterior followed by its
  // LAND).
  uint32_t next_ref = 1;
  Hall hall = make_hall(next_ref);
  esm::Cell cellar = make_cellar(next_ref);
  std::vector<ExteriorCell> exterior = make_exterior(next_ref);

  esm::Header header;
  header.file_type = esm::file_type::kEsm;
  header.author = std::string(kAuthor);
  header.description = "lxengine sample data set: a hall of 17 lights, a cellar, a 3x3 coast";
  CountingWriter esm(header);
  esm.add(global_record());
  esm.add(region_record());
  esm.add_all(land_texture_records());
  esm.add_all(object_records());
  esm.add_all(light_records());
  esm.add(hall.cell);
  esm.add(cellar);
  m.cells.push_back(describe(hall.cell, false, lights));
  m.cells.push_back(describe(cellar, false, lights));
  for (const ExteriorCell& e : exterior) {
    esm.add(e.cell);
    esm.add(e.land);
    m.cells.push_back(describe(e.cell, true, lights));
  }
  m.esm_records = esm.counts();
  std::vector<uint8_t> master = esm.finish();

  Patch patch = make_patch(hall, master.size());
  m.patch_records = patch.records;
  m.patch = patch.effects;
  CellManifest& hall_m = m.cells.front();
  std::vector<esm::CellRef> merged = merge_refs(hall.cell, patch.hall);
  hall_m.refs_after_patch = merged.size();
  hall_m.lights_after_patch = static_cast<size_t>(
      std::count_if(merged.begin(), merged.end(), [&](const esm::CellRef& r) { return lights.is_light(r.id); }));

  g.files.push_back({std::string(kEsmName), std::move(master)});
  g.files.push_back({std::string(kPatchName), std::move(patch.bytes)});
  g.files.push_back({std::string(kBsaName), std::move(archive)});
  for (const GeneratedFile& f : g.files) m.files.push_back({f.name, f.bytes.size()});
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return g;
}

}  // namespace lx::sample
