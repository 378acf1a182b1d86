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
  std::span<const int> query(const glm::vec3& p) const;
  size_t cell_count() const { return cells_.size() ? cells_.size() - 1 : 0; }

 private:
  glm::vec3 min_{0.0f};
  float inv_cell_ = 0.0f;
  glm::ivec3 res_{0};
  std::vector<uint32_t> cells_;  // CSR offsets, one more than cells
  std::vector<int> items_;
};

}  // namespace lx::trace
