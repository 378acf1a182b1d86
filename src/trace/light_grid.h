// Which lights can reach a point: a uniform grid over the lights' spheres of
// influence, so that a shading point only loops over (and casts shadow rays
// to) the lights whose attenuation is not zero there. Lists keep ascending
// light order, so sums over them add in the same order as
// scene::direct_lighting over all lights.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace lx::trace {

struct LightReach {
  int light = -1;          // index into scene.lights
  glm::vec3 centre{0.0f};
  float reach = 0.0f;      // no point farther than this from the centre is lit
};

class LightGrid {
 public:
  LightGrid() = default;
  // `lights` in the order lists should have (ascending index).
  explicit LightGrid(std::span<const LightReach> lights);

  // The lights whose sphere may contain p (a superset: callers still check
  // the distance).
  // Inline: camera packets query it for every lane.
  std::span<const int> query(const glm::vec3& p) const;
  size_t cell_count() const { return cells_.size() ? cells_.size() - 1 : 0; }

 private:
  glm::vec3 min_{0.0f};
  float inv_cell_ = 0.0f;
  glm::ivec3 res_{0};
  std::vector<uint32_t> cells_;  // CSR offsets, one more than cells
  std::vector<int> items_;
};

inline std::span<const int> LightGrid::query(const glm::vec3& p) const {
  if (cells_.empty()) return {};
  glm::vec3 g = (p - min_) * inv_cell_;
  if (!(g.x >= 0.0f && g.y >= 0.0f && g.z >= 0.0f)) return {};
  glm::ivec3 c(g);
  if (c.x >= res_.x || c.y >= res_.y || c.z >= res_.z) {
    // On the far faces a point may round up into the next cell.
    if (g.x > res_.x || g.y > res_.y || g.z > res_.z) return {};
    c = glm::min(c, res_ - 1);
  }
  size_t i = (static_cast<size_t>(c.z) * res_.y + c.y) * res_.x + c.x;
  return {items_.data() + cells_[i], items_.data() + cells_[i + 1]};
}

}  // namespace lx::trace
