// Picking on the CPU: which instance a ray through a pixel meets first, for
// tools that let a user point at what they see (lx view's click). No
// acceleration structure: a pick is one ray, done when the user clicks, and
// a bounds test per instance leaves few triangles to try.
#pragma once

#include <limits>
#include <optional>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace lx::scene {

// origin + t * direction for t in [t_min, t_max]; direction is unit length,
// so t is a world distance from origin.
struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 1.0f, 0.0f};
  float t_min = 0.0f;
  float t_max = std::numeric_limits<float>::max();
};

// The ray through (x, y) of a width x height frame, in the frame the
// rasterizer draws (raster::project_to_pixel's: x to the right, y down from
// the top row, pixel centres at .5, so pixel (i, j) is (i + .5, j + .5)).
// Perspective rays start at the eye; orthographic ones on the plane through
// it. t_min and t_max are where the ray crosses the near and far planes, so
// that a pick meets only what the rasterizer can show. The camera is read as
// view_matrix / projection_matrix (camera.h, the rasterizer's) read it (field of view clamped to
// 1..179 degrees, the same fallback for an up vector along the view).
Ray pixel_ray(const Camera& camera, int width, int height, float x, float y);

struct PickHit {
  int instance = -1;           // index into Scene::instances
  float distance = 0.0f;       // t along the ray
  glm::vec3 point{0.0f};       // world space
  glm::vec3 normal{0.0f};      // the triangle's, world space, unit, from its winding (counter-clockwise front)
};

// Whether pick() looks at an instance: not an overlay (its base is hit
// instead), and not additive (a halo or a flame sprite, which lights what
// is behind it rather than hiding it). Terrain and placeholders count.
bool pickable(const Scene& scene, const Instance& inst);

// The nearest triangle the ray meets over the pickable instances: per
// instance a world bounds test, then Moller-Trumbore in mesh space. Back
// faces are skipped where the rasterizer culls them (materials that are not
// two-sided; a mirroring transform flips which side is the back, as it does
// on the screen).
std::optional<PickHit> pick(const Scene& scene, const Ray& ray);

// World bounds of one instance (its mesh's, computed from the positions
// when the mesh has none, through its transform), as the rasterizer culls
// and chooses lights with them.
Bounds instance_bounds(const Scene& scene, const Instance& inst);

}  // namespace lx::scene
