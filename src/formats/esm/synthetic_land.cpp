#include "formats/esm/synthetic_land.h"

#include <cmath>
#include <vector>

namespace lx::esm::synthetic {

uint64_t hash3(uint64_t seed, int64_t a, int64_t b, int64_t c) {
  Rng r(seed ^ (static_cast<uint64_t>(a) * 0x9E3779B97F4A7C15ull) ^ (static_cast<uint64_t>(b) * 0xC2B2AE3D27D4EB4Full) ^
        (static_cast<uint64_t>(c) * 0x165667B19E3779F9ull));
  return r.next();
}

namespace {

// Value noise in [-1, 1] on a lattice of `spacing` world units, smoothly
// interpolated. Only +, *, and comparisons: the same result everywhere.
float value_noise(uint64_t seed, int octave, double wx, double wy, double spacing) {
  double fx = std::floor(wx / spacing), fy = std::floor(wy / spacing);
  auto ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  double tx = wx / spacing - fx, ty = wy / spacing - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  auto at = [&](int64_t x, int64_t y) {
    return static_cast<double>(hash3(seed, x, y, octave) >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  };
  double a = at(ix, iy), b = at(ix + 1, iy), c = at(ix, iy + 1), d = at(ix + 1, iy + 1);
  double top = a + (b - a) * tx, bottom = c + (d - c) * tx;
  return static_cast<float>(top + (bottom - top) * ty);
}

// World height at a world position: hills over a gently raised plain, with
// the lowest parts under water (z < 0).
float world_height(uint64_t seed, double wx, double wy) {
  float h = 300.0f;
  h += 2400.0f * value_noise(seed, 0, wx, wy, 24576.0);
  h += 600.0f * value_noise(seed, 1, wx, wy, 6144.0);
  h += 120.0f * value_noise(seed, 2, wx, wy, 1024.0);
  return h;
}

}  // namespace

Land make_land(uint64_t seed, int32_t x, int32_t y, uint32_t textures) {
  Land l;
  l.grid_x = x;
  l.grid_y = y;
  l.flags = land_flags::kHeights | land_flags::kColors | land_flags::kTextures;
  const double x0 = kLandCellSize * x, y0 = kLandCellSize * y, step = kLandCellSize / (kLandSide - 1);
  // The field on the vertices plus a one-vertex border, for the normals.
  constexpr int kRing = kLandSide + 2;
  std::vector<float> field(kRing * kRing);
  for (int vy = -1; vy <= kLandSide; ++vy)
    for (int vx = -1; vx <= kLandSide; ++vx)
      field[(vy + 1) * kRing + vx + 1] = world_height(seed, x0 + vx * step, y0 + vy * step);
  auto at = [&](int vx, int vy) { return field[(vy + 1) * kRing + vx + 1]; };
  std::array<float, kLandVertices> world;
  for (int vy = 0; vy < kLandSide; ++vy)
    for (int vx = 0; vx < kLandSide; ++vx) world[vy * kLandSide + vx] = at(vx, vy);
  // Snap the offset to a whole step so that the stored terrain is exactly
  // the quantised field, the same on both sides of a cell edge.
  l.heights = LandHeights::encode(world, std::floor(world[0] / kLandHeightScale));
  std::array<float, kLandVertices> q = l.heights->decode();
  l.world_map.resize(81);
  auto wm = world_map_heights(q);
  std::copy(wm.begin(), wm.end(), l.world_map.begin());

  l.normals.resize(kLandVertices * 3);
  l.colors.resize(kLandVertices * 3);
  for (int vy = 0; vy < kLandSide; ++vy) {
    for (int vx = 0; vx < kLandSide; ++vx) {
      float nx = at(vx - 1, vy) - at(vx + 1, vy), ny = at(vx, vy - 1) - at(vx, vy + 1);
      float nz = static_cast<float>(2 * step);
      float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      size_t i = static_cast<size_t>(vy * kLandSide + vx) * 3;
      l.normals[i] = static_cast<int8_t>(std::lround(127.0f * nx / len));
      l.normals[i + 1] = static_cast<int8_t>(std::lround(127.0f * ny / len));
      l.normals[i + 2] = static_cast<int8_t>(std::lround(127.0f * nz / len));
      float h = q[static_cast<size_t>(vy * kLandSide + vx)];
      uint64_t n = hash3(seed, int64_t{x} * 64 + vx, int64_t{y} * 64 + vy, 7);
      uint8_t jitter = static_cast<uint8_t>(n & 31);
      l.colors[i] = static_cast<uint8_t>(h < 0 ? 150 + jitter : 200 + (jitter & 15));
      l.colors[i + 1] = static_cast<uint8_t>(200 + (jitter & 31));
      l.colors[i + 2] = static_cast<uint8_t>(h < 0 ? 220 : 170 + jitter);
    }
  }
  std::array<uint16_t, kLandTextures> tex;
  for (int ty = 0; ty < kLandTextureSide; ++ty) {
    for (int tx = 0; tx < kLandTextureSide; ++tx) {
      // Patches of 4x4 tiles share a texture; 1 in 8 patches is the default.
      uint64_t n = hash3(seed, x * 4 + tx / 4, y * 4 + ty / 4, 11);
      tex[ty * kLandTextureSide + tx] = (n % 8 == 0 || textures == 0) ? 0 : static_cast<uint16_t>(1 + (n >> 8) % textures);
    }
  }
  l.textures = tex;
  return l;
}

}  // namespace lx::esm::synthetic
