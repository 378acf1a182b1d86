#include "lx/map_render.h"


#include "scene/particles.h"

namespace lx::cli {

void apply_map_lighting(scene::Scene& s) {
  scene::Environment& e = s.environment;
  e.interior = false;
  e.fog = false;
  e.ambient = glm::vec3(0.3f);
  e.sun_color = glm::vec3(0.7f);
  e.sun_direction = glm::normalize(glm::vec3(-0.3f, -0.3f, 0.7f));
  s.lights.clear();
}

scene::Camera block_camera(const scene::Scene& s, const map::TileScheme& scheme, const map::Block& b) {
  map::Grid first = scheme.block_first_cell(b);
  float side = float(scheme.cells_per_block * map::kCellUnits);
  glm::vec2 centre(float(first.x * map::kCellUnits) + side * 0.5f, float(first.y * map::kCellUnits) + side * 0.5f);
  scene::Bounds bb = s.bounds();
  float top = bb.empty() ? 1000.0f : bb.max.z, bottom = bb.empty() ? -1000.0f : bb.min.z;
  scene::Camera c;
  c.orthographic = true;
  c.position = {centre.x, centre.y, top + 100.0f};
  c.target = {centre.x, centre.y, bottom};
  c.up = {0.0f, 1.0f, 0.0f};  // north up
  c.ortho_height = side;
  c.near_plane = 1.0f;
  c.far_plane = top - bottom + 200.0f;
  return c;
}

std::string BlockRenderer::key() const { return picture_key(renderer_.choices()); }

image::Image BlockRenderer::render(scene::Scene& s, const map::TileScheme& scheme, const map::Block& b, Context& ctx) {
  apply_map_lighting(s);
  scene::Camera cam = block_camera(s, scheme, b);
  scene::bake_particles(s, cam);
  return renderer_.render(s, cam, scheme.block_px(), scheme.block_px(), ctx);
}

}  // namespace lx::cli
