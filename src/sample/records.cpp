#include "sample/records.h"

#include <cstring>

#include "sample/models.h"
#include "sample/sample.h"
#include "sample/textures.h"

namespace lx::sample {

namespace {

template <class T>
esm::Field field(esm::FourCC tag, const T& v) {
  esm::Field f{tag, std::vector<uint8_t>(sizeof(T))};
  std::memcpy(f.data.data(), &v, sizeof(T));
  return f;
}

esm::Object object(esm::FourCC type, std::string_view id, std::string_view name, Model model) {
  esm::Object o;
  o.type = type;
  o.id = std::string(id);
  o.name = std::string(name);
  o.model = model_ref(model);
  return o;
}

esm::Object misc(std::string_view id, std::string_view name, Model model, float weight, int32_t value) {
  esm::Object o = object("MISC", id, name, model);
  struct [[gnu::packed]] {
    float weight;
    int32_t value;
    uint32_t flags;
  } mcdt{weight, value, 0};
  o.other.push_back(field("MCDT", mcdt));
  return o;
}

esm::Object container(std::string_view id, std::string_view name, Model model, float capacity) {
  esm::Object o = object("CONT", id, name, model);
  o.other.push_back(field("CNDT", capacity));
  o.other.push_back(field("FLAG", uint32_t{8}));  // bit 8 is always set
  return o;
}

esm::Light light(std::string_view id, std::string_view name, int32_t radius, uint32_t color, uint32_t flags) {
  esm::Light l;
  l.id = std::string(id);
  l.name = std::string(name);
  l.radius = radius;
  l.color = color;
  l.flags = flags;
  l.time = -1;
  return l;
}

esm::Light carried(esm::Light l, Model model, float weight, int32_t value, int32_t time) {
  l.model = model_ref(model);
  l.weight = weight;
  l.value = value;
  l.time = time;
  l.flags |= esm::light_flags::kCanCarry;
  return l;
}

}  // namespace

std::vector<esm::Object> object_records() {
  return {
      object("STAT", ids::kFloorTile, "", Model::FloorTile),
      object("STAT", ids::kCeiling, "", Model::Ceiling),
      object("STAT", ids::kWall, "", Model::Wall),
      object("STAT", ids::kWallDoor, "", Model::WallDoor),
      object("STAT", ids::kPillar, "", Model::Pillar),
      object("STAT", ids::kArch, "", Model::Arch),
      object("STAT", ids::kTable, "", Model::Table),
      object("STAT", ids::kRug, "", Model::Rug),
      object("STAT", ids::kBanner, "", Model::Banner),
      object("STAT", ids::kStatue, "", Model::Statue),
      object("STAT", ids::kRock, "", Model::Rock),
      object("STAT", ids::kTree, "", Model::Tree),
      object("STAT", ids::kHut, "", Model::Hut),
      object("STAT", ids::kDock, "", Model::Dock),
      misc(ids::kGoblet, "Goblet", Model::Goblet, 1, 12),
      container(ids::kCrate, "Crate", Model::Crate, 200),
      container(ids::kBarrel, "Barrel", Model::Barrel, 150),
  };
}

std::vector<esm::Light> light_records() {
  namespace f = esm::light_flags;
  return {
      carried(light(ids::kCandle, "Candle", 128, rgb(168, 120, 64), f::kFire), Model::Candle, 1, 2, 600),
      carried(light(ids::kTorch, "Torch", 320, rgb(255, 150, 70), f::kFire | f::kFlicker), Model::WallTorch, 4, 3,
              300),
      light(ids::kLightBlue, "", 512, rgb(70, 100, 255), 0),
      light(ids::kLightGreen, "", 256, rgb(90, 230, 100), 0),
      light(ids::kLightRed, "", 384, rgb(230, 50, 40), 0),
      light(ids::kLightWhite, "", 1024, rgb(255, 250, 235), 0),
      light(ids::kLightDark, "", 384, rgb(160, 160, 160), f::kNegative),
      light(ids::kLightFire, "", 512, rgb(255, 140, 50), f::kFire),
      carried(light(ids::kLanternOff, "Unlit Candle", 160, rgb(255, 220, 150), f::kOffByDefault), Model::Candle, 1,
              2, 600),
  };
}

std::vector<esm::LandTexture> land_texture_records() {
  std::vector<esm::LandTexture> out;
  for (size_t i = 0; i < kTerrainTextures.size(); ++i) {
    esm::LandTexture t;
    t.id = "lx_" + std::string(texture_stem(kTerrainTextures[i]));
    t.index = static_cast<uint32_t>(i);
    t.texture = texture_ref(kTerrainTextures[i]);
    out.push_back(std::move(t));
  }
  return out;
}

esm::Region region_record() {
  esm::Region r;
  r.id = std::string(kRegionId);
  r.name = std::string(kRegionName);
  r.weather = {60, 20, 5, 5, 8, 2, 0, 0, 0, 0};
  r.map_color = rgb(96, 140, 80);
  return r;
}

esm::Global global_record() {
  esm::Global g;
  g.id = std::string(ids::kGlobal);
  g.kind = 's';
  g.value = 1;
  return g;
}

esm::Light patched_light_record() {
  for (esm::Light l : light_records())
    if (l.id == kPatchRecolouredLight) {
      l.color = rgb(255, 176, 40);
      return l;
    }
  return {};
}

esm::Object patched_statue_record() {
  for (esm::Object o : object_records())
    if (o.id == kPatchRemodelledStatic) {
      o.model = std::string(kPatchStatueModel);
      return o;
    }
  return {};
}

esm::Light new_patch_light_record() { return light(kPatchNewLight, "", 320, rgb(40, 210, 200), 0); }

}  // namespace lx::sample
