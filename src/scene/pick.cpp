#include "scene/pick.h"

#include <algorithm>
#include <cmath>

#include "scene/camera.h"

namespace lx::scene {

Ray pixel_ray(const Camera& c, int width, int height, float x, float y) {
  // view_matrix's basis (glm::lookAt's s, u, f) ...
  ViewBasis basis = view_basis(c);
  glm::vec3 f = basis.forward, s = basis.right, u = basis.up;
  // ... and projection_matrix's planes and extents, run backwards.
  float near_plane = std::max(c.near_plane, 1e-4f);
  float far_plane = std::max(c.far_plane, near_plane * 2.0f);
  float aspect = float(std::max(width, 1)) / float(std::max(height, 1));
  float nx = 2.0f * x / float(std::max(width, 1)) - 1.0f;
  float ny = 1.0f - 2.0f * y / float(std::max(height, 1));
  Ray r;
  if (c.orthographic) {
    float h = c.ortho_height * 0.5f, w = h * aspect;
    r.origin = c.position + s * (nx * w) + u * (ny * h);
    r.direction = f;
    r.t_min = near_plane, r.t_max = far_plane;
    return r;
  }
  float t = std::tan(glm::radians(std::clamp(c.fov_degrees, 1.0f, 179.0f)) * 0.5f);
  glm::vec3 d = glm::normalize(f + s * (nx * aspect * t) + u * (ny * t));
  float along = glm::dot(d, f);  // > 0: the frame is inside the view cone
  r.origin = c.position;
  r.direction = d;
  r.t_min = near_plane / along, r.t_max = far_plane / along;
  return r;
}

Bounds instance_bounds(const Scene& scene, const Instance& inst) {
  if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) return {};
  const Mesh& m = scene.meshes[inst.mesh];
  Bounds b = m.bounds;
  if (b.empty())
    for (const glm::vec3& p : m.positions) b.add(p);
  return b.transformed(inst.transform);
}

bool pickable(const Scene& scene, const Instance& inst) {
  if (inst.overlay_of >= 0) return false;
  if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) return false;
  if (inst.material < 0 || size_t(inst.material) >= scene.materials.size()) return false;
  const Material& m = scene.materials[inst.material];
  return !(m.alpha_mode == AlphaMode::Blend && m.dst_blend == BlendFactor::One);
}

namespace {

// Slabs: the t interval where the ray is inside the box, clipped to [lo, hi].
bool ray_box(const Ray& r, const Bounds& b, float lo, float hi) {
  if (b.empty()) return false;
  for (int a = 0; a < 3; ++a) {
    float inv = 1.0f / r.direction[a];  // +-inf along an axis the ray does not move on
    float t0 = (b.min[a] - r.origin[a]) * inv, t1 = (b.max[a] - r.origin[a]) * inv;
    if (inv < 0.0f) std::swap(t0, t1);
    // NaN (origin on a slab face, direction 0 there) keeps the interval as it was.
    if (t0 > lo) lo = t0;
    if (t1 < hi) hi = t1;
    if (lo > hi) return false;
  }
  return true;
}

}  // namespace

std::optional<PickHit> pick(const Scene& scene, const Ray& ray) {
  std::optional<PickHit> best;
  float best_t = ray.t_max;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (!pickable(scene, inst)) continue;
    if (!ray_box(ray, instance_bounds(scene, inst), ray.t_min, best_t)) continue;
    glm::mat3 linear(inst.transform);
    float det = glm::determinant(linear);
    if (!(std::abs(det) > 1e-20f)) continue;  // flattened to nothing: not on the screen either
    // In mesh space t stays the world distance: the direction is mapped, not normalised.
    glm::mat4 inv = glm::inverse(inst.transform);
    glm::vec3 o = glm::vec3(inv * glm::vec4(ray.origin, 1.0f));
    glm::vec3 d = glm::mat3(inv) * ray.direction;
    const Mesh& m = scene.meshes[inst.mesh];
    bool two_sided = scene.materials[inst.material].two_sided;
    float facing = det > 0.0f ? 1.0f : -1.0f;
    int best_tri = -1;
    for (size_t k = 0; k + 2 < m.indices.size(); k += 3) {
      uint32_t ia = m.indices[k], ib = m.indices[k + 1], ic = m.indices[k + 2];
      if (ia >= m.positions.size() || ib >= m.positions.size() || ic >= m.positions.size()) continue;
      const glm::vec3 &a = m.positions[ia], &b = m.positions[ib], &c = m.positions[ic];
      glm::vec3 e1 = b - a, e2 = c - a;
      glm::vec3 p = glm::cross(d, e2);
      float tri_det = glm::dot(e1, p);  // -dot(d, cross(e1, e2)): > 0 when the ray meets the front
      if (two_sided ? tri_det == 0.0f : tri_det * facing <= 0.0f) continue;
      float inv_det = 1.0f / tri_det;
      glm::vec3 s = o - a;
      float bu = glm::dot(s, p) * inv_det;
      if (bu < 0.0f || bu > 1.0f) continue;
      glm::vec3 q = glm::cross(s, e1);
      float bv = glm::dot(d, q) * inv_det;
      if (bv < 0.0f || bu + bv > 1.0f) continue;
      float t = glm::dot(e2, q) * inv_det;
      if (t < ray.t_min || t >= best_t) continue;
      best_t = t;
      best_tri = int(k);
    }
    if (best_tri < 0) continue;
    const glm::vec3 &a = m.positions[m.indices[best_tri]], &b = m.positions[m.indices[best_tri + 1]],
                    &c = m.positions[m.indices[best_tri + 2]];
    // Winding normals map by the inverse transpose, times the determinant's sign so that a mirror keeps
    // the winding's side (the world triangle's own cross product).
    glm::vec3 n = glm::transpose(glm::mat3(inv)) * glm::cross(b - a, c - a) * facing;
    PickHit h;
    h.instance = int(i);
    h.distance = best_t;
    h.point = ray.origin + ray.direction * best_t;
    h.normal = glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
    best = h;
  }
  return best;
}

}  // namespace lx::scene
