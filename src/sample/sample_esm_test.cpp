// The sample's plugins, read back with lxengine's own parser and checked
// against the manifest and against what a scene loader needs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "formats/bsa/archive.h"
#include "formats/esm/cell.h"
#include "formats/esm/land.h"
#include "formats/esm/landtexture.h"
#include "formats/esm/light.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin.h"
#include "sample/models.h"
#include "sample/sample_test_util.h"

namespace lx::sample {
namespace {

using test::file_bytes;
using test::shared;

esm::Plugin open_esm() { return esm::Plugin::view(file_bytes(kEsmName), std::string(kEsmName)); }
esm::Plugin open_patch() { return esm::Plugin::view(file_bytes(kPatchName), std::string(kPatchName)); }

std::map<std::string, esm::Light, std::less<>> lights_of(const esm::Plugin& p) {
  std::map<std::string, esm::Light, std::less<>> out;
  p.for_each("LIGH", [&](const esm::RecordView& r) {
    esm::Light l = p.load<esm::Light>(r);
    out[to_lower(l.id)] = l;
  });
  return out;
}

size_t count_lights(const std::vector<esm::CellRef>& refs, const std::map<std::string, esm::Light, std::less<>>& lights) {
  size_t n = 0;
  for (const esm::CellRef& r : refs) n += lights.count(to_lower(r.id));
  return n;
}

std::vector<esm::Cell> cells_of(const esm::Plugin& p) {
  std::vector<esm::Cell> out;
  p.for_each("CELL", [&](const esm::RecordView& r) { out.push_back(p.load<esm::Cell>(r)); });
  return out;
}

TEST(SampleEsm, HeaderAndRecordCountsMatchTheManifest) {
  esm::Plugin p = open_esm();
  EXPECT_EQ(p.header().file_type, esm::file_type::kEsm);
  EXPECT_EQ(p.header().author, kAuthor);
  EXPECT_TRUE(p.header().masters.empty());
  EXPECT_EQ(p.header().record_count, p.size());
  EXPECT_EQ(p.type_counts(), shared().manifest.esm_records);
  for (esm::FourCC t : {esm::FourCC("STAT"), esm::FourCC("MISC"), esm::FourCC("CONT"), esm::FourCC("LIGH"),
                        esm::FourCC("LTEX"), esm::FourCC("CELL"), esm::FourCC("LAND"), esm::FourCC("REGN")})
    EXPECT_GT(p.type_counts()[t], 0u) << t.str();
}

TEST(SampleEsm, CellsMatchTheManifestAndTheConstants) {
  esm::Plugin p = open_esm();
  auto lights = lights_of(p);
  const Manifest& m = shared().manifest;
  std::vector<esm::Cell> cells = cells_of(p);
  ASSERT_EQ(cells.size(), m.cells.size());
  size_t exteriors = 0;
  for (const esm::Cell& c : cells) {
    const CellManifest* cm = c.interior() ? m.cell(c.name) : m.exterior(c.grid_x, c.grid_y);
    ASSERT_NE(cm, nullptr) << c.name << " " << c.grid_x << "," << c.grid_y;
    EXPECT_EQ(c.refs.size(), cm->refs);
    EXPECT_EQ(count_lights(c.refs, lights), cm->lights);
    if (c.exterior()) {
      ++exteriors;
      EXPECT_GE(c.grid_x, kExteriorMin);
      EXPECT_LE(c.grid_x, kExteriorMax);
      EXPECT_GE(c.grid_y, kExteriorMin);
      EXPECT_LE(c.grid_y, kExteriorMax);
      EXPECT_EQ(c.region, kRegionId);
    } else {
      ASSERT_TRUE(c.ambient.has_value()) << c.name;
      EXPECT_GT(c.ambient->fog_density, 0);
    }
  }
  EXPECT_EQ(exteriors, kExteriorCells);

  const CellManifest* hall = m.cell(kHallName);
  ASSERT_NE(hall, nullptr);
  EXPECT_EQ(hall->refs, kHallRefs);
  EXPECT_EQ(hall->lights, kHallLights);
  EXPECT_EQ(hall->lights_on, kHallLights);
  const CellManifest* cellar = m.cell(kCellarName);
  ASSERT_NE(cellar, nullptr);
  EXPECT_EQ(cellar->lights, kCellarLights);
}

TEST(SampleEsm, HallIsLaidOutInsideItsWallsWithMixedLights) {
  esm::Plugin p = open_esm();
  auto lights = lights_of(p);
  auto r = p.find("CELL", kHallName);
  ASSERT_TRUE(r);
  esm::Cell hall = p.load<esm::Cell>(*r);
  EXPECT_TRUE(hall.interior());
  std::set<int32_t> radii;
  std::set<uint32_t> colours;
  size_t negative = 0, flicker = 0;
  float dimmest = 1e9f, brightest = 0;
  for (const esm::CellRef& ref : hall.refs) {
    // Walls sit on the outline; everything else inside it, floor to ceiling.
    EXPECT_LE(std::abs(ref.pos.pos[0]), kHallSizeX / 2 + 1) << ref.id;
    EXPECT_LE(std::abs(ref.pos.pos[1]), kHallSizeY / 2 + 1) << ref.id;
    EXPECT_GE(ref.pos.pos[2], 0) << ref.id;
    EXPECT_LE(ref.pos.pos[2], kHallWallHeight) << ref.id;
    auto it = lights.find(to_lower(ref.id));
    if (it == lights.end()) continue;
    const esm::Light& l = it->second;
    radii.insert(l.radius);
    colours.insert(l.color);
    negative += l.has(esm::light_flags::kNegative);
    flicker += l.has(esm::light_flags::kFlicker);
    auto rgb = l.rgb();
    float power = static_cast<float>(rgb[0] + rgb[1] + rgb[2]) * static_cast<float>(l.radius);
    if (!l.has(esm::light_flags::kNegative)) {
      dimmest = std::min(dimmest, power);
      brightest = std::max(brightest, power);
    }
  }
  // A real hall: floor, walls with doors, two rows of pillars under
  // arches, furniture, a rug, banners, a statue, torches.
  std::map<std::string, size_t> ids;
  std::set<float> pillar_rows;
  for (const esm::CellRef& ref : hall.refs) {
    ++ids[to_lower(ref.id)];
    if (iequals(ref.id, "lx_pillar")) pillar_rows.insert(ref.pos.pos[1]);
  }
  EXPECT_EQ(ids["lx_floor_tile"] * 256 * 256, static_cast<size_t>(kHallSizeX * kHallSizeY));
  EXPECT_GE(ids["lx_wall_door"], 1u);
  EXPECT_EQ((ids["lx_wall"] + ids["lx_wall_door"]) * 256, static_cast<size_t>(2 * (kHallSizeX + kHallSizeY)));
  EXPECT_EQ(pillar_rows.size(), 2u);
  EXPECT_GE(ids["lx_pillar"], 8u);
  EXPECT_GE(ids["lx_arch"], 4u);
  for (const char* id : {"lx_table", "lx_candle", "lx_crate", "lx_barrel", "lx_banner", "lx_torch", "lx_goblet"})
    EXPECT_GE(ids[id], 2u) << id;
  EXPECT_EQ(ids["lx_rug"], 1u);
  EXPECT_EQ(ids["lx_statue"], 1u);

  EXPECT_GE(radii.size(), 5u);
  EXPECT_GE(colours.size(), 6u);
  EXPECT_GE(negative, 1u);
  EXPECT_GE(flicker, 1u);
  EXPECT_GT(brightest, 10 * dimmest);
}

TEST(SampleEsm, EveryReferenceNamesARecordAndIsNumberedOnce) {
  esm::Plugin p = open_esm();
  std::set<uint32_t> seen;
  for (const esm::Cell& c : cells_of(p)) {
    for (const esm::CellRef& r : c.refs) {
      EXPECT_EQ(r.ref_num.master, 0);
      EXPECT_TRUE(seen.insert(r.ref_num.index).second) << r.ref_num.index;
      bool found = false;
      for (esm::FourCC t : esm::Object::placeable_types()) found = found || p.find(t, r.id).has_value();
      EXPECT_TRUE(found) << r.id;
      EXPECT_FALSE(r.deleted);
      if (r.scale) {
        EXPECT_GE(*r.scale, 0.5f);
        EXPECT_LE(*r.scale, 2.0f);
      }
      if (c.exterior()) {
        // World coordinates, inside the cell that lists it.
        EXPECT_EQ(static_cast<int>(std::floor(r.pos.pos[0] / esm::kLandCellSize)), c.grid_x) << r.id;
        EXPECT_EQ(static_cast<int>(std::floor(r.pos.pos[1] / esm::kLandCellSize)), c.grid_y) << r.id;
      }
    }
  }
  // Numbered as the Construction Set does: 1, 2, 3, ...
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(*seen.begin(), 1u);
  EXPECT_EQ(*seen.rbegin(), seen.size());
}

TEST(SampleEsm, EveryModelAndTerrainTextureIsInTheArchive) {
  bsa::Archive a = bsa::Archive::view(file_bytes(kBsaName), std::string(kBsaName));
  for (std::string_view name : {kEsmName, kPatchName}) {
    esm::Plugin p = esm::Plugin::view(file_bytes(name), std::string(name));
    size_t models = 0;
    for (const esm::RecordView& r : p) {
      if (auto modl = r.find("MODL")) {
        ++models;
        EXPECT_TRUE(a.contains("meshes\\" + modl->string())) << name << ": " << modl->string();
      }
      if (r.type() == esm::LandTexture::kType) {
        esm::LandTexture t = p.load<esm::LandTexture>(r);
        EXPECT_TRUE(a.contains(test::resolve_texture(t.texture))) << t.texture;
      }
    }
    EXPECT_GT(models, 0u) << name;
  }
}

TEST(SampleEsm, LandRecordsFollowTheirCellsAndUseTheLandTextures) {
  esm::Plugin p = open_esm();
  std::set<uint32_t> ltex;
  p.for_each("LTEX", [&](const esm::RecordView& r) { ltex.insert(p.load<esm::LandTexture>(r).index); });
  ASSERT_EQ(ltex.size(), 4u);
  std::optional<esm::Cell> last_exterior;
  size_t lands = 0;
  std::set<uint16_t> used;
  for (const esm::RecordView& r : p) {
    if (r.type() == esm::Cell::kType) {
      esm::Cell c = p.load<esm::Cell>(r);
      last_exterior = c.exterior() ? std::optional(c) : std::nullopt;
    } else if (r.type() == esm::Land::kType) {
      esm::Land land = p.load<esm::Land>(r);
      ASSERT_TRUE(last_exterior) << "LAND not right after its exterior CELL";
      EXPECT_EQ(land.grid_x, last_exterior->grid_x);
      EXPECT_EQ(land.grid_y, last_exterior->grid_y);
      last_exterior.reset();
      EXPECT_TRUE(land.heights_valid());
      EXPECT_TRUE(land.colors_valid());
      EXPECT_TRUE(land.textures_valid());
      EXPECT_EQ(land.normals.size(), esm::kLandVertices * 3);
      EXPECT_EQ(land.world_map.size(), 81u);
      for (uint16_t v : *land.textures) {
        ASSERT_GE(v, 1u);
        EXPECT_TRUE(ltex.count(v - 1u)) << v;
        used.insert(v);
      }
      ++lands;
    }
  }
  EXPECT_EQ(lands, kExteriorCells);
  EXPECT_EQ(used.size(), ltex.size()) << "every terrain texture is used somewhere";
}

TEST(SampleEsm, ExteriorHasLightsAndStatics) {
  esm::Plugin p = open_esm();
  auto lights = lights_of(p);
  std::map<std::string, size_t> ids;
  size_t light_refs = 0, off = 0;
  for (const esm::Cell& c : cells_of(p)) {
    if (c.interior()) continue;
    for (const esm::CellRef& r : c.refs) {
      ++ids[to_lower(r.id)];
      auto it = lights.find(to_lower(r.id));
      if (it == lights.end()) continue;
      ++light_refs;
      off += it->second.has(esm::light_flags::kOffByDefault);
    }
  }
  EXPECT_GE(ids["lx_rock"], 10u);
  EXPECT_GE(ids["lx_tree"], 10u);
  EXPECT_EQ(ids["lx_hut"], 3u);
  EXPECT_EQ(ids["lx_dock"], 1u);
  EXPECT_GE(light_refs, 3u);
  EXPECT_EQ(off, 1u);
  size_t manifest_lights = 0, manifest_on = 0;
  for (const CellManifest& c : shared().manifest.cells)
    if (!c.interior) {
      manifest_lights += c.lights;
      manifest_on += c.lights_on;
    }
  EXPECT_EQ(manifest_lights, light_refs);
  EXPECT_EQ(manifest_on, light_refs - off);
}

// The patch, merged onto the master the way the game does it (FORMATS.md
// 1.3, 1.4), independently of the generator's own merge.
TEST(SamplePatch, HeaderNamesTheMasterWithItsSize) {
  esm::Plugin patch = open_patch();
  EXPECT_EQ(patch.header().file_type, esm::file_type::kEsp);
  EXPECT_EQ(patch.header().author, kAuthor);
  ASSERT_EQ(patch.header().masters.size(), 1u);
  EXPECT_EQ(patch.header().masters[0].name, kEsmName);
  EXPECT_EQ(patch.header().masters[0].size, file_bytes(kEsmName).size());
  EXPECT_EQ(patch.type_counts(), shared().manifest.patch_records);
}

TEST(SamplePatch, MergedHallMatchesTheManifest) {
  esm::Plugin master = open_esm(), patch = open_patch();
  auto lights = lights_of(master);
  for (auto& [id, l] : lights_of(patch)) lights[id] = l;

  esm::Cell hall = master.load<esm::Cell>(*master.find("CELL", kHallName));
  auto pr = patch.find("CELL", kHallName);
  ASSERT_TRUE(pr);
  esm::Cell delta = patch.load<esm::Cell>(*pr);
  EXPECT_EQ(delta.ambient, hall.ambient);

  // Key (file, index): file 0 = lxsample.esm, 1 = the patch.
  std::map<std::pair<int, uint32_t>, esm::CellRef> merged;
  for (const esm::CellRef& r : hall.refs) merged[{0, r.ref_num.index}] = r;
  size_t deletions = 0, replacements = 0, additions = 0;
  for (const esm::CellRef& r : delta.refs) {
    ASSERT_LE(r.ref_num.master, 1);
    std::pair<int, uint32_t> key{r.ref_num.master == 1 ? 0 : 1, r.ref_num.index};
    if (r.ref_num.master == 1) {
      ASSERT_TRUE(merged.count(key)) << "the patch names a reference the master lacks";
    }
    if (r.deleted) {
      merged.erase(key);
      ++deletions;
    } else {
      (merged.count(key) ? replacements : additions) += 1;
      merged[key] = r;
    }
  }
  const PatchManifest& effects = shared().manifest.patch;
  EXPECT_EQ(deletions, effects.deleted_refs.size());
  EXPECT_EQ(replacements, effects.replaced_refs.size());
  EXPECT_EQ(additions, effects.added_refs.size());
  EXPECT_GE(deletions, 1u);
  EXPECT_GE(additions, 1u);
  for (const RefEffect& e : effects.deleted_refs) EXPECT_FALSE(merged.count({0, e.index})) << e.id;
  for (const RefEffect& e : effects.added_refs) EXPECT_TRUE(merged.count({1, e.index})) << e.id;

  std::vector<esm::CellRef> refs;
  for (auto& [k, r] : merged) refs.push_back(r);
  const CellManifest* hm = shared().manifest.cell(kHallName);
  ASSERT_NE(hm, nullptr);
  EXPECT_EQ(refs.size(), hm->refs_after_patch);
  EXPECT_EQ(count_lights(refs, lights), hm->lights_after_patch);
  EXPECT_EQ(hm->lights_after_patch, kHallLights);
  EXPECT_NE(hm->refs_after_patch, hm->refs);
}

TEST(SamplePatch, OverridesReplaceTheMastersRecords) {
  esm::Plugin master = open_esm(), patch = open_patch();
  esm::Light before = master.load<esm::Light>(*master.find("LIGH", kPatchRecolouredLight));
  esm::Light after = patch.load<esm::Light>(*patch.find("LIGH", kPatchRecolouredLight));
  EXPECT_NE(before.color, after.color);
  EXPECT_EQ(before.radius, after.radius);
  esm::Object statue = patch.load<esm::Object>(*patch.find("STAT", kPatchRemodelledStatic));
  EXPECT_EQ(statue.model, kPatchStatueModel);
  EXPECT_EQ(statue.model, model_ref(Model::StatueGilded));
  EXPECT_NE(master.load<esm::Object>(*master.find("STAT", kPatchRemodelledStatic)).model, statue.model);
  EXPECT_FALSE(master.find("LIGH", kPatchNewLight));
  EXPECT_TRUE(patch.find("LIGH", kPatchNewLight));
  for (const auto& [type, id] : shared().manifest.patch.overridden) {
    EXPECT_TRUE(master.find(type, id)) << id;
    EXPECT_TRUE(patch.find(type, id)) << id;
  }
}

TEST(SampleDeterminism, TwoRunsWriteTheSameBytes) {
  Generated again = generate();
  ASSERT_EQ(again.files.size(), shared().files.size());
  for (size_t i = 0; i < again.files.size(); ++i) {
    EXPECT_EQ(again.files[i].name, shared().files[i].name);
    EXPECT_TRUE(again.files[i].bytes == shared().files[i].bytes) << again.files[i].name;
  }
  EXPECT_EQ(again.manifest.esm_records, shared().manifest.esm_records);
  EXPECT_EQ(again.manifest.models, shared().manifest.models);
}

}  // namespace
}  // namespace lx::sample
