#include "scene/scene.h"

namespace lx::scene {

Bounds Bounds::transformed(const glm::mat4& m) const {
  Bounds out;
  if (empty()) return out;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 c{(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
    out.add(glm::vec3(m * glm::vec4(c, 1.0f)));
  }
  return out;
}

void Mesh::compute_bounds() {
  bounds = Bounds{};
  for (const auto& p : positions) bounds.add(p);
}

Bounds Scene::bounds() const {
  Bounds b;
  for (const Instance& inst : instances)
    if (inst.mesh >= 0 && static_cast<size_t>(inst.mesh) < meshes.size())
      b.add(meshes[inst.mesh].bounds.transformed(inst.transform));
  return b;
}

size_t Scene::triangle_count() const {
  size_t n = 0;
  for (const Instance& inst : instances)
    if (inst.mesh >= 0 && static_cast<size_t>(inst.mesh) < meshes.size()) n += meshes[inst.mesh].triangle_count();
  return n;
}

}  // namespace lx::scene
