#include "raster/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace lx::raster {

std::optional<glm::vec2> project_to_pixel(const scene::Camera& c, int width, int height, const glm::vec3& p) {
  glm::mat4 vp = projection_matrix(c, float(width) / float(height)) * view_matrix(c);
  glm::vec4 clip = vp * glm::vec4(p, 1.0f);
  if (clip.w <= 0.0f) return std::nullopt;
  glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return glm::vec2((ndc.x * 0.5f + 0.5f) * float(width), (0.5f - ndc.y * 0.5f) * float(height));
}

Frustum Frustum::from(const glm::mat4& m) {
  // Gribb & Hartmann: rows of the combined matrix added and subtracted.
  Frustum f;
  glm::vec4 r0(m[0][0], m[1][0], m[2][0], m[3][0]);
  glm::vec4 r1(m[0][1], m[1][1], m[2][1], m[3][1]);
  glm::vec4 r2(m[0][2], m[1][2], m[2][2], m[3][2]);
  glm::vec4 r3(m[0][3], m[1][3], m[2][3], m[3][3]);
  f.planes = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
  return f;
}

bool Frustum::intersects(const scene::Bounds& b) const {
  if (b.empty()) return false;
  for (const glm::vec4& pl : planes) {
    // The box corner furthest along the plane's normal.
    glm::vec3 v{pl.x >= 0 ? b.max.x : b.min.x, pl.y >= 0 ? b.max.y : b.min.y, pl.z >= 0 ? b.max.z : b.min.z};
    if (pl.x * v.x + pl.y * v.y + pl.z * v.z + pl.w < 0.0f) return false;
  }
  return true;
}

}  // namespace lx::raster
