#include "sample/exterior.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "sample/layout.h"
#include "sample/models.h"
#include "sample/noise.h"
#include "sample/records.h"
#include "sample/sample.h"
#include "sample/terrain.h"

namespace lx::sample {

namespace {

constexpr float kCell = esm::kLandCellSize;
constexpr float kMin = kCell * kExteriorMin, kMax = kCell * (kExteriorMax + 1);

struct Spot {
  float x, y, radius;
};

class Scatter {
 public:
  // Is there room at (x, y) for something of this radius?
  bool free(float x, float y, float radius) const {
    for (const Spot& s : taken_) {
      float dx = s.x - x, dy = s.y - y, r = s.radius + radius;
      if (dx * dx + dy * dy < r * r) return false;
    }
    return true;
  }
  void take(float x, float y, float radius) { taken_.push_back({x, y, radius}); }

 private:
  std::vector<Spot> taken_;
};

// References go to the cell that holds their position.
class World {
 public:
  explicit World(uint32_t& next) : next_(next) {
    for (int gx = kExteriorMin; gx <= kExteriorMax; ++gx)
      for (int gy = kExteriorMin; gy <= kExteriorMax; ++gy) {
        ExteriorCell c;
        c.cell.flags = esm::cell_flags::kHasWater;
        c.cell.grid_x = gx;
        c.cell.grid_y = gy;
        c.cell.region = std::string(kRegionId);
        c.cell.map_color = rgb(96, 140, 80);
        c.land = make_land(gx, gy);
        cells_.push_back(std::move(c));
      }
  }
  void add(std::string_view id, float x, float y, float z, float rz, std::optional<float> scale = {}) {
    int gx = static_cast<int>(std::floor(x / kCell)), gy = static_cast<int>(std::floor(y / kCell));
    for (ExteriorCell& c : cells_)
      if (c.cell.grid_x == gx && c.cell.grid_y == gy) {
        Placer(c.cell, next_).add(id, x, y, z, rz, scale);
        return;
      }
  }
  std::vector<ExteriorCell> take() { return std::move(cells_); }

 private:
  uint32_t& next_;
  std::vector<ExteriorCell> cells_;
};

constexpr float kTau = 6.2831853f;

}  // namespace

std::vector<ExteriorCell> make_exterior(uint32_t& next_index) {
  World world(next_index);
  Scatter scatter;

  // Huts inland, doors turned roughly towards the sea, each with a torch
  // beside its door.
  struct HutSpot {
    float x, y, rz;
  };
  for (const HutSpot& h : {HutSpot{-2200, 2600, 3.0f}, HutSpot{1600, 4200, 3.4f}, HutSpot{5200, 1400, 2.7f}}) {
    // Stand on the lowest corner: the walls' skirt reaches down the slope.
    float z = 1e9f;
    for (float cx : {-192.0f, 192.0f})
      for (float cy : {-160.0f, 160.0f}) {
        auto [ox, oy] = turn(cx, cy, h.rz);
        z = std::min(z, terrain_height(h.x + ox, h.y + oy));
      }
    world.add(ids::kHut, h.x, h.y, z, h.rz);
    auto [tx, ty] = turn(96, 160, h.rz);
    world.add(ids::kTorch, h.x + tx, h.y + ty, z + 180, h.rz);
    scatter.take(h.x, h.y, 400);
  }

  // The dock: from the water's edge south of the origin, running out to sea.
  float edge = 0;
  for (float y = 0; y > kMin; y -= 16)
    if (terrain_height(0, y) < 16) {
      edge = y;
      break;
    }
  const float dock_y = edge + 96, dock_z = 40;
  world.add(ids::kDock, 0, dock_y, dock_z, kFaceSouth);
  world.add(ids::kLanternOff, 40, dock_y - kDockLength + 48, dock_z, 0);
  scatter.take(0, dock_y - kDockLength / 2, kDockLength / 2 + 64);

  // A camp fire (a light without a mesh) in a ring of small rocks.
  const float fire_x = -1200, fire_y = 1100, fire_z = terrain_height(fire_x, fire_y);
  world.add(ids::kLightFire, fire_x, fire_y, fire_z + 40, 0);
  for (int k = 0; k < 3; ++k) {
    float a = kTau * static_cast<float>(k) / 3;
    float x = fire_x + 64 * std::cos(a), y = fire_y + 64 * std::sin(a);
    world.add(ids::kRock, x, y, terrain_height(x, y) - 8, a, 0.5f);
  }
  scatter.take(fire_x, fire_y, 160);

  // Rocks (on land or in the shallows) and trees (on gentle land), at
  // hashed spots with room around them.
  auto scatter_some = [&](std::string_view id, int want, uint32_t seed, float radius, float min_h, float max_slope) {
    int placed = 0;
    for (int k = 0; placed < want && k < 4000; ++k) {
      float x = lerp(kMin + 256, kMax - 256, hash01(k, 0, 0, seed));
      float y = lerp(kMin + 256, kMax - 256, hash01(k, 1, 0, seed));
      float h = terrain_height(x, y);
      if (h < min_h || terrain_slope(x, y) > max_slope || !scatter.free(x, y, radius)) continue;
      float rz = kTau * hash01(k, 2, 0, seed);
      float scale = 0.75f + 0.5f * hash01(k, 3, 0, seed);
      world.add(id, x, y, h - 8, rz, scale);
      scatter.take(x, y, radius);
      ++placed;
    }
  };
  scatter_some(ids::kRock, 28, 4001, 160, -120, 0.6f);
  scatter_some(ids::kTree, 40, 4002, 240, 96, 0.35f);
  return world.take();
}

}  // namespace lx::sample
