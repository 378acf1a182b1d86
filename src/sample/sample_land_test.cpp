// The exterior's terrain as a renderer reads it back from the LAND records.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "formats/esm/land.h"
#include "formats/esm/plugin.h"
#include "sample/sample_test_util.h"
#include "sample/terrain.h"

namespace lx::sample {
namespace {

using Heights = std::array<float, esm::kLandVertices>;

std::map<std::pair<int, int>, esm::Land> lands() {
  esm::Plugin p = esm::Plugin::view(test::file_bytes(kEsmName), std::string(kEsmName));
  std::map<std::pair<int, int>, esm::Land> out;
  p.for_each("LAND", [&](const esm::RecordView& r) {
    esm::Land l = p.load<esm::Land>(r);
    out[{l.grid_x, l.grid_y}] = l;
  });
  return out;
}

size_t at(int x, int y) { return static_cast<size_t>(y) * esm::kLandSide + static_cast<size_t>(x); }

TEST(SampleLand, HeightsDecodeToTheTerrainFunction) {
  for (auto& [grid, land] : lands()) {
    Heights h = land.heights->decode();
    for (int y = 0; y < esm::kLandSide; y += 8)
      for (int x = 0; x < esm::kLandSide; x += 8) {
        float wx = esm::kLandCellSize * static_cast<float>(grid.first) + 128.0f * static_cast<float>(x);
        float wy = esm::kLandCellSize * static_cast<float>(grid.second) + 128.0f * static_cast<float>(y);
        ASSERT_EQ(h[at(x, y)], terrain_height(wx, wy)) << grid.first << "," << grid.second << " vertex " << x << "," << y;
      }
    std::array<int8_t, 81> wnam = esm::world_map_heights(h);
    EXPECT_TRUE(std::equal(wnam.begin(), wnam.end(), land.world_map.begin()));
  }
}

TEST(SampleLand, NeighboursShareTheirEdges) {
  auto all = lands();
  ASSERT_EQ(all.size(), kExteriorCells);
  for (auto& [grid, land] : all) {
    Heights h = land.heights->decode();
    if (auto east = all.find({grid.first + 1, grid.second}); east != all.end()) {
      Heights e = east->second.heights->decode();
      for (int y = 0; y < esm::kLandSide; ++y) {
        ASSERT_EQ(h[at(64, y)], e[at(0, y)]);
        for (int k = 0; k < 3; ++k) ASSERT_EQ(land.normals[at(64, y) * 3 + k], east->second.normals[at(0, y) * 3 + k]);
      }
    }
    if (auto north = all.find({grid.first, grid.second + 1}); north != all.end()) {
      Heights n = north->second.heights->decode();
      for (int x = 0; x < esm::kLandSide; ++x) ASSERT_EQ(h[at(x, 64)], n[at(x, 0)]);
    }
  }
}

TEST(SampleLand, ShoreRunsBelowSeaLevelToTheSouth) {
  auto all = lands();
  for (int gx = kExteriorMin; gx <= kExteriorMax; ++gx) {
    Heights south = all.at({gx, kExteriorMin}).heights->decode();
    Heights north = all.at({gx, kExteriorMax}).heights->decode();
    EXPECT_LT(*std::min_element(south.begin(), south.end()), -200) << "water in cell " << gx << "," << kExteriorMin;
    EXPECT_GT(*std::min_element(north.begin(), north.end()), 0) << "dry land in cell " << gx << "," << kExteriorMax;
    // Going south along a column, the land ends up under the sea.
    EXPECT_LT(south[at(32, 0)], 0);
  }
}

TEST(SampleLand, NormalsFollowTheSlopes) {
  for (auto& [grid, land] : lands()) {
    Heights h = land.heights->decode();
    for (int y = 1; y < esm::kLandSide - 1; y += 3)
      for (int x = 1; x < esm::kLandSide - 1; x += 3) {
        size_t v = at(x, y);
        float nx = land.normals[v * 3], ny = land.normals[v * 3 + 1], nz = land.normals[v * 3 + 2];
        float len = std::sqrt(nx * nx + ny * ny + nz * nz);
        ASSERT_NEAR(len, 127, 2);
        ASSERT_GT(nz, 0);
        float dx = (h[at(x + 1, y)] - h[at(x - 1, y)]) / 256, dy = (h[at(x, y + 1)] - h[at(x, y - 1)]) / 256;
        float l = std::sqrt(dx * dx + dy * dy + 1);
        ASSERT_NEAR(nx / 127, -dx / l, 0.02) << x << "," << y;
        ASSERT_NEAR(ny / 127, -dy / l, 0.02) << x << "," << y;
      }
  }
}

TEST(SampleLand, ColoursVaryButStayLight) {
  for (auto& [grid, land] : lands()) {
    uint8_t lo = 255, hi = 0;
    for (uint8_t c : land.colors) {
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
    EXPECT_GT(lo, 150);
    EXPECT_GT(hi - lo, 10);
  }
}

}  // namespace
}  // namespace lx::sample
