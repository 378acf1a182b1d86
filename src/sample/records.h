// The sample's base records: the placeable objects (STAT, MISC, CONT), the
// lights (LIGH), the terrain textures (LTEX), the region and a global.
// IDs are the constants the layouts place.
#pragma once

#include <string_view>
#include <vector>

#include "formats/esm/global.h"
#include "formats/esm/landtexture.h"
#include "formats/esm/light.h"
#include "formats/esm/object.h"
#include "formats/esm/region.h"

namespace lx::sample {

namespace ids {
inline constexpr std::string_view kFloorTile = "lx_floor_tile";
inline constexpr std::string_view kCeiling = "lx_ceiling";
inline constexpr std::string_view kWall = "lx_wall";
inline constexpr std::string_view kWallDoor = "lx_wall_door";
inline constexpr std::string_view kPillar = "lx_pillar";
inline constexpr std::string_view kArch = "lx_arch";
inline constexpr std::string_view kTable = "lx_table";
inline constexpr std::string_view kRug = "lx_rug";
inline constexpr std::string_view kBanner = "lx_banner";
inline constexpr std::string_view kStatue = "lx_statue";
inline constexpr std::string_view kRock = "lx_rock";
inline constexpr std::string_view kTree = "lx_tree";
inline constexpr std::string_view kHut = "lx_hut";
inline constexpr std::string_view kDock = "lx_dock";
inline constexpr std::string_view kGoblet = "lx_goblet";  // MISC
inline constexpr std::string_view kCrate = "lx_crate";    // CONT
inline constexpr std::string_view kBarrel = "lx_barrel";  // CONT
// LIGH
inline constexpr std::string_view kCandle = "lx_candle";
inline constexpr std::string_view kTorch = "lx_torch";  // flickers
inline constexpr std::string_view kLightBlue = "lx_light_blue";
inline constexpr std::string_view kLightGreen = "lx_light_green";
inline constexpr std::string_view kLightRed = "lx_light_red";
inline constexpr std::string_view kLightWhite = "lx_light_white";  // far brighter and wider than the rest
inline constexpr std::string_view kLightDark = "lx_light_dark";    // negative
inline constexpr std::string_view kLightFire = "lx_light_fire";
inline constexpr std::string_view kLanternOff = "lx_lantern_off";  // off by default
inline constexpr std::string_view kGlobal = "lx_sample_version";
}  // namespace ids

// STAT, then MISC, then CONT (the Construction Set's order).
std::vector<esm::Object> object_records();
std::vector<esm::Light> light_records();
// Indices 0.. in kTerrainTextures order; VTEX value = index + 1.
std::vector<esm::LandTexture> land_texture_records();
esm::Region region_record();
esm::Global global_record();

// The patch's versions: kPatchRecolouredLight with its new colour, the
// statue with kPatchStatueModel, and the new kPatchNewLight.
esm::Light patched_light_record();
esm::Object patched_statue_record();
esm::Light new_patch_light_record();

// 0x00BBGGRR from bytes.
constexpr uint32_t rgb(uint8_t r, uint8_t g, uint8_t b) {
  return static_cast<uint32_t>(r) | static_cast<uint32_t>(g) << 8 | static_cast<uint32_t>(b) << 16;
}

}  // namespace lx::sample
