// The unshadowed sum over a light list, lit + sum_i light_term_i, for
// several points at once. lighting.h's light_term is the definition; the
// kernel (light_sum_lanes.inc) does the same sequence of float operations on
// each lane, SSE or AVX, one light per step in list order, so each point's
// result is bit for bit the scalar sum (light_sum_test.cpp holds it to
// that). The ray tracer's primary rays spent more time in this loop than
// anywhere else of their own.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "scene/lighting.h"

namespace lx::trace {

class LightTable {
 public:
  LightTable() = default;
  LightTable(std::span<const scene::PointLight> lights, scene::Attenuation mode);

  // lit + the terms of the lights `list` names (indices into the lights
  // the table was made from), for a surface with this diffuse colour.
  glm::vec3 sum(glm::vec3 lit, std::span<const int> list, const glm::vec3& p, const glm::vec3& n,
                const glm::vec3& diffuse) const;

  // The first `width` (4 or 8) points of q, which share one list: *lit[k] +=
  // each light's term at point k, in list order, the same operations as
  // sum() on each lane. One light per step for all the lanes, so the steps'
  // long chains of square roots and divisions run side by side. The lanes
  // are read and written in place (packing them into arrays first stalled
  // on store forwarding).
  static constexpr int kMaxLanes = 8;
  struct Lanes {
    const glm::vec3* p[kMaxLanes];
    const glm::vec3* n[kMaxLanes];
    const glm::vec3* diffuse[kMaxLanes];
    glm::vec3* lit[kMaxLanes];
  };
  void sum_lanes(const Lanes& q, std::span<const int> list, int width) const;
  // The same for kMaxLanes points given as arrays, one per component (a
  // caller that holds its points as vectors stores them so): r, g, b[k] +=
  // each light's term at point k. The same operations, so the same floats.
  struct Arrays {
    const float *px, *py, *pz, *nx, *ny, *nz, *kx, *ky, *kz;
    float *r, *g, *b;
  };
  void sum_arrays(const Arrays& q, std::span<const int> list) const;
  // 8 where the CPU has AVX (eight lanes in one register), else 4 (SSE2).
  // A width of 8 without AVX runs as two groups of 4, with the same result.
  static int lane_width();

 private:
  scene::Attenuation mode_ = scene::Attenuation::Vanilla;
  // By light index: position, effective radius, cull radius, and colour
  // with the sign of a negative light folded in (exact: negation commutes
  // with rounding).
  std::vector<float> x_, y_, z_, radius_, cut_, r_, g_, b_;
};

}  // namespace lx::trace
