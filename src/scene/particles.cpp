#include "scene/particles.h"

#include <algorithm>
#include <cmath>

namespace lx::scene {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

// The view's right and up axes in world space.
void view_axes(const Camera& c, glm::vec3& forward, glm::vec3& right, glm::vec3& up) {
  forward = c.target - c.position;
  forward = glm::length(forward) > 0 ? glm::normalize(forward) : glm::vec3(0, 1, 0);
  right = glm::cross(forward, c.up);
  if (!(glm::length(right) > 1e-6f)) right = glm::cross(forward, std::fabs(forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0));
  right = glm::normalize(right);
  up = glm::cross(right, forward);
}

}  // namespace

size_t bake_particles(Scene& scene, const Camera& camera) {
  glm::vec3 forward, right, up;
  view_axes(camera, forward, right, up);
  size_t squares = 0;
  for (const Particles& set : scene.particles) {
    if (set.material < 0 || static_cast<size_t>(set.material) >= scene.materials.size()) continue;
    size_t n = std::min({set.positions.size(), set.sizes.size(), set.colors.size()});
    // osgParticle scales sizes with the particle system's frame (OpenMW sets
    // LOCAL_COORDINATES); scene transforms are uniformly scaled.
    float scale = glm::length(glm::vec3(set.transform[0]));
    // The normal every particle shades with: OpenMW gives a particle system
    // one fixed normal, (0.3, 0.3, 0.3) in its own space
    // (components/nifosg/particle.cpp, ParticleSystem).
    glm::vec3 normal = glm::mat3(set.transform) * glm::vec3(1.0f);
    normal = glm::length(normal) > 0 ? glm::normalize(normal) : -forward;

    struct Sprite {
      glm::vec3 centre;
      float half;
      glm::vec4 color;
      float depth;
    };
    std::vector<Sprite> sprites;
    sprites.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      glm::vec3 c = glm::vec3(set.transform * glm::vec4(set.positions[i], 1.0f));
      float half = std::fabs(set.sizes[i]) * scale;
      if (!finite(c) || !std::isfinite(half) || half == 0 || !finite(set.colors[i])) continue;
      sprites.push_back({c, half, set.colors[i], glm::dot(c - camera.position, forward)});
    }
    // Far to near (osgParticle's SORT_BACK_TO_FRONT, as nifloader.cpp asks).
    std::stable_sort(sprites.begin(), sprites.end(), [](const Sprite& a, const Sprite& b) { return a.depth > b.depth; });

    Mesh mesh;
    mesh.name = "particles " + set.source;
    mesh.uvs.resize(1);
    mesh.positions.reserve(sprites.size() * 4);
    for (const Sprite& s : sprites) {
      auto base = static_cast<uint32_t>(mesh.positions.size());
      glm::vec3 r = right * s.half, u = up * s.half;
      // Bottom left, bottom right, top right, top left: counter-clockwise
      // seen from the camera (right × up points back at it).
      const glm::vec3 corners[4] = {s.centre - r - u, s.centre + r - u, s.centre + r + u, s.centre - r + u};
      const glm::vec2 uv[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
      for (int k = 0; k < 4; ++k) {
        mesh.positions.push_back(corners[k]);
        mesh.normals.push_back(normal);
        mesh.colors.push_back(s.color);
        mesh.uvs[0].push_back(uv[k]);
      }
      for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + k);
    }
    squares += sprites.size();
    if (sprites.empty()) continue;
    mesh.compute_bounds();
    Instance inst;
    inst.mesh = static_cast<int>(scene.meshes.size());
    inst.material = set.material;
    inst.source = set.source;
    scene.meshes.push_back(std::move(mesh));
    scene.instances.push_back(std::move(inst));
  }
  scene.particles.clear();
  return squares;
}

}  // namespace lx::scene
