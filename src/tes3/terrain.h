// LAND to scene meshes: 65x65 vertices a cell, 128 units apart, heights
// already in world units; VNML normals (computed from the heights when the
// record has none); VCLR vertex colours; and the 16x16 texture grid,
// blended: each texture the cell's tiles (and the neighbours' edge tiles)
// use becomes one full-grid layer whose vertex alpha is its weight, the
// heaviest opaque at the bottom and the others coplanar overlays
// (scene::Instance::overlay_of) blended over it in order.
#pragma once

#include "scene/scene.h"
#include "tes3/models.h"
#include "tes3/world.h"

namespace lx::tes3 {

struct TerrainStats {
  size_t meshes = 0;
  size_t triangles = 0;
  size_t textures = 0;
};

// Adds the terrain of exterior cell (x, y) to the scene as instances with an
// identity transform. Without a LAND record nothing is added.
TerrainStats add_terrain(const World& world, int32_t x, int32_t y, SceneModels& models, scene::Scene& scene);

// A water plane over the square [x0, x1] x [y0, y1] at height z.
void add_water(scene::Scene& scene, glm::vec2 min, glm::vec2 max, float z);

}  // namespace lx::tes3
