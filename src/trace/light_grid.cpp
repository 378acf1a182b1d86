#include "trace/light_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lx::trace {

namespace {
constexpr int kMaxCellsPerAxis = 64;

bool usable(const LightReach& l) {
  return l.reach > 0.0f && std::isfinite(l.reach) && std::isfinite(l.centre.x + l.centre.y + l.centre.z);
}
}  // namespace

LightGrid::LightGrid(std::span<const LightReach> lights) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  std::vector<float> reaches;
  for (const LightReach& l : lights) {
    if (!usable(l)) continue;
    lo = glm::min(lo, l.centre - l.reach);
    hi = glm::max(hi, l.centre + l.reach);
    reaches.push_back(l.reach);
  }
  if (reaches.empty()) return;
  // Cells about the size of a typical light's reach: a point then sees few
  // lists' worth of far lights, and the grid stays small.
  std::nth_element(reaches.begin(), reaches.begin() + reaches.size() / 2, reaches.end());
  glm::vec3 extent = hi - lo;
  float longest = std::max({extent.x, extent.y, extent.z});
  float cell = std::max(reaches[reaches.size() / 2], longest / kMaxCellsPerAxis);
  cell = std::max(cell, 1e-3f);
  min_ = lo;
  inv_cell_ = 1.0f / cell;
  for (int a = 0; a < 3; ++a) res_[a] = std::clamp(static_cast<int>(std::ceil(extent[a] * inv_cell_)), 1, kMaxCellsPerAxis);

  size_t n = static_cast<size_t>(res_.x) * res_.y * res_.z;
  std::vector<uint32_t> counts(n + 1, 0);
  auto for_cells = [&](const LightReach& l, auto&& fn) {
    glm::ivec3 a = glm::clamp(glm::ivec3(glm::floor((l.centre - l.reach - min_) * inv_cell_)), glm::ivec3(0), res_ - 1);
    glm::ivec3 b = glm::clamp(glm::ivec3(glm::floor((l.centre + l.reach - min_) * inv_cell_)), glm::ivec3(0), res_ - 1);
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) {
          glm::vec3 cmin = min_ + glm::vec3(x, y, z) * cell, cmax = cmin + cell;
          glm::vec3 q = glm::clamp(l.centre, cmin, cmax);
          if (glm::dot(q - l.centre, q - l.centre) <= l.reach * l.reach * 1.0001f)
            fn((static_cast<size_t>(z) * res_.y + y) * res_.x + x);
        }
  };
  for (const LightReach& l : lights)
    if (usable(l)) for_cells(l, [&](size_t c) { ++counts[c + 1]; });
  for (size_t i = 0; i < n; ++i) counts[i + 1] += counts[i];
  items_.resize(counts[n]);
  std::vector<uint32_t> fill(counts.begin(), counts.end() - 1);
  for (const LightReach& l : lights)
    if (usable(l)) for_cells(l, [&](size_t c) { items_[fill[c]++] = l.light; });
  cells_ = std::move(counts);
}

}  // namespace lx::trace
