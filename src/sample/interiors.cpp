#include "sample/interiors.h"

#include <algorithm>
#include <vector>

#include "sample/layout.h"
#include "sample/models.h"
#include "sample/records.h"
#include "sample/sample.h"

namespace lx::sample {

namespace {

enum class Side { South, North, East, West };

struct WallSide {
  Side side;
  float rz;  // the wall (and anything mounted on it) faces into the room
};
constexpr WallSide kSides[4] = {{Side::South, kFaceNorth}, {Side::North, kFaceSouth}, {Side::East, kFaceWest},
                                {Side::West, kFaceEast}};

float side_rz(Side s) {
  for (const WallSide& w : kSides)
    if (w.side == s) return w.rz;
  return 0;
}

// Walls centred on the edges of the rectangle |x| <= hx, |y| <= hy, one per
// kWallWidth; `doors` lists (side, segment) pairs that get a door opening.
void ring_of_walls(Placer& p, float hx, float hy, const std::vector<std::pair<Side, int>>& doors) {
  for (const WallSide& w : kSides) {
    bool along_x = w.side == Side::South || w.side == Side::North;
    float half = along_x ? hx : hy;
    int n = static_cast<int>(2 * half / kWallWidth);
    for (int i = 0; i < n; ++i) {
      float t = -half + kWallWidth / 2 + kWallWidth * static_cast<float>(i);
      bool door = std::find(doors.begin(), doors.end(), std::pair{w.side, i}) != doors.end();
      std::string_view id = door ? ids::kWallDoor : ids::kWall;
      switch (w.side) {
        case Side::South: p.add(id, t, -hy, 0, w.rz); break;
        case Side::North: p.add(id, t, hy, 0, w.rz); break;
        case Side::East: p.add(id, hx, t, 0, w.rz); break;
        case Side::West: p.add(id, -hx, t, 0, w.rz); break;
      }
    }
  }
}

// Something mounted on the inner face of a wall at `along` (x for the
// north and south walls, y for east and west), `z` up.
uint32_t on_wall(Placer& p, std::string_view id, float hx, float hy, Side s, float along, float z) {
  float in = kWallThickness / 2;
  switch (s) {
    case Side::South: return p.add(id, along, -hy + in, z, side_rz(s));
    case Side::North: return p.add(id, along, hy - in, z, side_rz(s));
    case Side::East: return p.add(id, hx - in, along, z, side_rz(s));
    case Side::West: return p.add(id, -hx + in, along, z, side_rz(s));
  }
  return 0;
}

void floor_and_ceiling(Placer& p, float hx, float hy) {
  for (float y = -hy + kTileSize / 2; y < hy; y += kTileSize)
    for (float x = -hx + kTileSize / 2; x < hx; x += kTileSize) p.add(ids::kFloorTile, x, y, 0);
  for (float y = -hy + kCeilingSize / 2; y < hy; y += kCeilingSize)
    for (float x = -hx + kCeilingSize / 2; x < hx; x += kCeilingSize) p.add(ids::kCeiling, x, y, kWallHeight);
}

static_assert(kHallWallHeight == kWallHeight, "the hall is one wall piece high");

constexpr float kTorchHeight = 288;
constexpr float kBannerHeight = 480;

}  // namespace

Hall make_hall(uint32_t& next_index) {
  Hall h;
  esm::Cell& c = h.cell;
  c.name = std::string(kHallName);
  c.flags = esm::cell_flags::kInterior;
  c.ambient = esm::CellAmbient{rgb(48, 42, 56), rgb(70, 64, 80), rgb(24, 20, 28), 0.3f};
  Placer p(c, next_index);
  const float hx = kHallSizeX / 2, hy = kHallSizeY / 2;

  floor_and_ceiling(p, hx, hy);
  ring_of_walls(p, hx, hy, {{Side::South, 3}, {Side::South, 4}, {Side::East, 3}, {Side::West, 2}});

  // Two rows of pillars along the hall, arches between them.
  for (float y : {-320.0f, 320.0f}) {
    for (int i = -2; i <= 2; ++i) p.add(ids::kPillar, kPillarSpacing * static_cast<float>(i), y, 0);
    for (int i = 0; i < 4; ++i) p.add(ids::kArch, kPillarSpacing * (static_cast<float>(i) - 1.5f), y, 0);
  }

  // The statue in the middle, the rug east of it.
  p.add(ids::kStatue, 0, 0, 0);
  h.rug = p.add(ids::kRug, 512, 0, 0);

  // Tables with two candles and goblets each.
  struct Table {
    float x, y, rz;
    int goblets;
  };
  for (const Table& t : {Table{-560, 0, kFaceEast, 2}, Table{-384, 560, 0, 1}, Table{384, -560, 0, 1}}) {
    p.add(ids::kTable, t.x, t.y, 0, t.rz);
    for (float dx : {-48.0f, 48.0f}) p.add_on(ids::kCandle, t.x, t.y, 0, t.rz, dx, 0, kTableHeight);
    for (int g = 0; g < t.goblets; ++g)
      p.add_on(ids::kGoblet, t.x, t.y, 0, t.rz, 0, g == 0 ? 20.0f : -20.0f, kTableHeight);
  }

  // Crates (one stacked) in the north-east and south-west corners, barrels
  // in the other two.
  p.add(ids::kCrate, 900, 640, 0, 0.1f);
  p.add(ids::kCrate, 900, 530, 0, -0.15f);
  h.crate_to_delete = p.add(ids::kCrate, 900, 640, kCrateSize, 0.35f);
  p.add(ids::kCrate, -900, -640, 0, 0.2f);
  p.add(ids::kCrate, -790, -640, 0, 0);
  p.add(ids::kCrate, -900, -640, kCrateSize, -0.3f);
  for (float s : {-1.0f, 1.0f}) {
    p.add(ids::kBarrel, s * -920, s * 660, 0);
    p.add(ids::kBarrel, s * -830, s * 670, 0, 0.5f);
    p.add(ids::kBarrel, s * -920, s * 570, 0, 1.1f);
  }

  // Banners and torches on the walls.
  for (float x : {-512.0f, 0.0f, 512.0f}) on_wall(p, ids::kBanner, hx, hy, Side::North, x, kBannerHeight);
  for (float x : {-640.0f, 640.0f}) on_wall(p, ids::kBanner, hx, hy, Side::South, x, kBannerHeight);
  on_wall(p, ids::kBanner, hx, hy, Side::West, 448, kBannerHeight);
  for (float x : {-256.0f, 256.0f}) on_wall(p, ids::kTorch, hx, hy, Side::North, x, kTorchHeight);
  on_wall(p, ids::kTorch, hx, hy, Side::South, -384, kTorchHeight);
  h.torch_to_delete = on_wall(p, ids::kTorch, hx, hy, Side::South, 384, kTorchHeight);
  on_wall(p, ids::kTorch, hx, hy, Side::East, -384, kTorchHeight);
  on_wall(p, ids::kTorch, hx, hy, Side::West, -448, kTorchHeight);

  // Lights without a mesh: coloured, of different reach, one of them
  // negative, one far brighter than the rest.
  p.add(ids::kLightBlue, -768, 0, 420);
  p.add(ids::kLightGreen, 768, -560, 128);
  p.add(ids::kLightRed, -896, 640, 96);
  p.add(ids::kLightWhite, 0, 0, 480);
  p.add(ids::kLightDark, 896, 600, 64);
  return h;
}

esm::Cell make_cellar(uint32_t& next_index) {
  esm::Cell c;
  c.name = std::string(kCellarName);
  c.flags = esm::cell_flags::kInterior;
  c.ambient = esm::CellAmbient{rgb(20, 18, 16), rgb(30, 28, 26), rgb(10, 10, 12), 0.6f};
  Placer p(c, next_index);
  const float h = 512;
  floor_and_ceiling(p, h, h);
  ring_of_walls(p, h, h, {{Side::North, 1}});
  p.add(ids::kTable, 0, 0, 0);
  p.add(ids::kCandle, 40, 0, kTableHeight);
  p.add(ids::kGoblet, -30, 10, kTableHeight);
  on_wall(p, ids::kTorch, h, h, Side::South, 0, kTorchHeight);
  p.add(ids::kLightBlue, -380, 380, 160);
  p.add(ids::kBarrel, 400, 400, 0);
  p.add(ids::kBarrel, 310, 410, 0, 0.7f);
  p.add(ids::kBarrel, 400, 310, 0, 1.3f);
  p.add(ids::kBarrel, -400, -400, 0);
  p.add(ids::kBarrel, -310, -410, 0, 0.4f);
  p.add(ids::kCrate, -400, 400, 0);
  p.add(ids::kCrate, -400, 300, 0, 0.25f);
  p.add(ids::kCrate, -400, 400, kCrateSize, -0.2f);
  p.add(ids::kCrate, 400, -400, 0, 0.6f);
  return c;
}

}  // namespace lx::sample
