#include "sample/terrain.h"

#include <algorithm>
#include <cmath>

#include "sample/noise.h"
#include "sample/textures.h"

namespace lx::sample {

namespace {

constexpr uint32_t kSeed = 3001;
constexpr float kStep = esm::kLandCellSize / (esm::kLandSide - 1);  // 128 between vertices

float raw_height(float x, float y) {
  float d = y - shore_y(x);  // > 0 inland
  if (d <= 0) return std::max(-900.0f, 24 + d * 0.3f);
  float inland = 160 + 1500 * fbm(x / 5000, y / 5000, kSeed + 1, 4);
  return lerp(24, inland, smoothstep(0, 2600, d));
}

size_t index_of(size_t tile_x, size_t tile_y) { return tile_y * esm::kLandTextureSide + tile_x; }

}  // namespace

float shore_y(float x) { return -3600 + 1400 * (value_noise(x / 5000, 0.5f, kSeed) - 0.5f); }

float terrain_height(float x, float y) { return 8 * std::round(raw_height(x, y) / 8); }

float terrain_slope(float x, float y) {
  float dx = (terrain_height(x + kStep, y) - terrain_height(x - kStep, y)) / (2 * kStep);
  float dy = (terrain_height(x, y + kStep) - terrain_height(x, y - kStep)) / (2 * kStep);
  return std::sqrt(dx * dx + dy * dy);
}

esm::Land make_land(int gx, int gy) {
  esm::Land land;
  land.grid_x = gx;
  land.grid_y = gy;
  land.flags = esm::land_flags::kHeights | esm::land_flags::kColors | esm::land_flags::kTextures;
  const float ox = esm::kLandCellSize * static_cast<float>(gx), oy = esm::kLandCellSize * static_cast<float>(gy);

  std::array<float, esm::kLandVertices> heights{};
  land.normals.resize(esm::kLandVertices * 3);
  land.colors.resize(esm::kLandVertices * 3);
  for (int j = 0; j < esm::kLandSide; ++j) {
    for (int i = 0; i < esm::kLandSide; ++i) {
      float x = ox + kStep * static_cast<float>(i), y = oy + kStep * static_cast<float>(j);
      size_t v = static_cast<size_t>(j) * esm::kLandSide + static_cast<size_t>(i);
      float h = terrain_height(x, y);
      heights[v] = h;
      // Normals from the same function beyond the cell's edge, so that edge
      // normals agree with the neighbour's.
      float dx = (terrain_height(x + kStep, y) - terrain_height(x - kStep, y)) / (2 * kStep);
      float dy = (terrain_height(x, y + kStep) - terrain_height(x, y - kStep)) / (2 * kStep);
      float l = std::sqrt(dx * dx + dy * dy + 1);
      land.normals[v * 3 + 0] = static_cast<int8_t>(std::lround(-dx / l * 127));
      land.normals[v * 3 + 1] = static_cast<int8_t>(std::lround(-dy / l * 127));
      land.normals[v * 3 + 2] = static_cast<int8_t>(std::lround(1 / l * 127));
      // Vertex colours: a mottled tint, warmer by the water.
      float n = fbm(x / 3000, y / 3000, kSeed + 2, 3);
      float warm = 1 - smoothstep(0, 200, h);
      float base = 0.78f + 0.22f * n;
      land.colors[v * 3 + 0] = static_cast<uint8_t>(std::lround(255 * clamp01(base + 0.05f * warm)));
      land.colors[v * 3 + 1] = static_cast<uint8_t>(std::lround(255 * clamp01(base)));
      land.colors[v * 3 + 2] = static_cast<uint8_t>(std::lround(255 * clamp01(base - 0.08f * warm)));
    }
  }
  land.heights = esm::LandHeights::encode(heights);
  land.world_map.resize(81);
  std::array<int8_t, 81> wnam = esm::world_map_heights(heights);
  std::copy(wnam.begin(), wnam.end(), land.world_map.begin());

  // One texture per 512-unit tile, from the height and slope at its centre.
  std::array<uint16_t, esm::kLandTextures> tiles{};
  const float tile = esm::kLandCellSize / esm::kLandTextureSide;
  for (size_t ty = 0; ty < esm::kLandTextureSide; ++ty) {
    for (size_t tx = 0; tx < esm::kLandTextureSide; ++tx) {
      float x = ox + tile * (static_cast<float>(tx) + 0.5f), y = oy + tile * (static_cast<float>(ty) + 0.5f);
      float h = terrain_height(x, y);
      Tex t = Tex::Grass;
      if (h < 64) t = Tex::Sand;
      else if (terrain_slope(x, y) > 0.42f) t = Tex::Rock;
      else if (fbm(x / 2500, y / 2500, kSeed + 3, 2) > 0.62f) t = Tex::Dirt;
      size_t ltex = static_cast<size_t>(std::find(kTerrainTextures.begin(), kTerrainTextures.end(), t) -
                                        kTerrainTextures.begin());
      tiles[index_of(tx, ty)] = static_cast<uint16_t>(ltex + 1);
    }
  }
  land.textures = tiles;
  return land;
}

}  // namespace lx::sample
