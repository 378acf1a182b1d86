// Camera matrices and the frustum test, in Morrowind's Z-up world space
// (the camera's up vector carries the convention; nothing is re-based).
#pragma once

#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/scene.h"

namespace lx::raster {

// The scene layer's (scene/camera.h), so that the rasterizer and a picker agree on one camera.
using scene::projection_matrix;
using scene::view_matrix;

// Where a world point lands in a width x height frame: x to the right, y
// down from the top row, pixel centres at .5. Nothing when it is behind the
// camera.
std::optional<glm::vec2> project_to_pixel(const scene::Camera& camera, int width, int height, const glm::vec3& p);

struct Frustum {
  std::array<glm::vec4, 6> planes{};  // inside: dot(plane.xyz, p) + plane.w >= 0
  static Frustum from(const glm::mat4& view_projection);
  bool intersects(const scene::Bounds& box) const;
};

}  // namespace lx::raster
