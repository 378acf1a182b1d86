// The sample's NIF models, built with nif::Builder from MeshBuilder
// geometry. Each model is a "Scene Root" NiNode holding textured shapes;
// the light models (candle, wall torch) have an "AttachLight" node at the
// flame, whose shape has an emissive material and a glow map.
//
// Every model's origin and size is chosen for the layouts: the constants
// below are what the cell layouts place them by.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lx::sample {

enum class Model : uint8_t {
  FloorTile, Ceiling, Wall, WallDoor, Pillar, Arch, Crate, Barrel, Table, Candle, WallTorch, Rug, Banner,
  Statue, StatueGilded, Goblet, Rock, Tree, Hut, Dock,
  kCount
};
inline constexpr size_t kModelCount = static_cast<size_t>(Model::kCount);

// "floor_tile"
std::string_view model_stem(Model m);
// MODL as records write it: "lx\floor_tile.nif".
std::string model_ref(Model m);
// Where it is in the archive: "meshes\lx\floor_tile.nif".
std::string model_archive_path(Model m);

struct ModelFile {
  Model model;
  std::string path;  // model_archive_path
  std::vector<uint8_t> nif;
};
std::vector<ModelFile> make_models();
std::vector<uint8_t> make_model(Model m);

// Dimensions, in world units. Floors have their top at z = 0, walls and
// furniture stand on z = 0; wall-mounted models (torch, banner) have their
// back on the plane y = 0 and face +Y.
inline constexpr float kTileSize = 256;       // floor tile: square, top at 0
inline constexpr float kCeilingSize = 512;    // ceiling panel: square, underside (beam) at -32
inline constexpr float kWallWidth = 256;      // wall and door wall: along X, centred
inline constexpr float kWallThickness = 32;   // along Y, centred
inline constexpr float kWallHeight = 512;
inline constexpr float kDoorWidth = 128, kDoorHeight = 320;
inline constexpr float kPillarSpacing = 384;  // the arch spans one spacing, along X
inline constexpr float kTableHeight = 80;
inline constexpr float kTableLength = 160, kTableDepth = 96;
inline constexpr float kCrateSize = 96;
inline constexpr float kBarrelHeight = 112;
inline constexpr float kRugLength = 512, kRugWidth = 256;  // along X, along Y
inline constexpr float kDockLength = 768;     // from its origin along +Y, deck top at 0

}  // namespace lx::sample
