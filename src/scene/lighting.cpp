#include "scene/lighting.h"

#include <numeric>

namespace lx::scene {

std::string_view attenuation_name(Attenuation mode) {
  switch (mode) {
    case Attenuation::Vanilla: return "vanilla";
    case Attenuation::OpenMW: return "openmw";
    case Attenuation::Physical: return "physical";
    case Attenuation::InverseSquare: return "inverse-square";
  }
  return "vanilla";
}

std::string_view light_mode_name(LightMode mode) {
  switch (mode) {
    case LightMode::All: return "all";
    case LightMode::PerObject: return "per-object";
    case LightMode::NearestCamera: return "nearest-camera";
  }
  return "all";
}


glm::vec3 direct_lighting(const Scene& scene, Attenuation mode, const SurfaceColors& c, const glm::vec3& p,
                          const glm::vec3& n, std::span<const int> lights) {
  glm::vec3 lit = base_lighting(scene.environment, c, n);
  for (int i : lights) {
    const PointLight& l = scene.lights[i];
    if (l.flags.off_by_default) continue;
    lit += light_term(l, mode, c, l.position, p, n);
  }
  return glm::clamp(lit, 0.0f, 1.0f);
}

std::vector<int> select_lights(const Scene& scene, LightMode mode, Attenuation att, const Bounds& b,
                               const glm::vec3& camera, size_t max_lights) {
  std::vector<int> out;
  for (size_t i = 0; i < scene.lights.size(); ++i)
    if (!scene.lights[i].flags.off_by_default) out.push_back(static_cast<int>(i));
  if (mode == LightMode::All) return out;

  if (mode == LightMode::NearestCamera) {
    std::stable_sort(out.begin(), out.end(), [&](int a, int c) {
      return glm::distance(scene.lights[a].position, camera) < glm::distance(scene.lights[c].position, camera);
    });
  } else {
    // Keep lights whose sphere touches the box; rank by radius over squared
    // distance from the box centre (OpenMW: closer and larger first).
    glm::vec3 centre = b.center();
    std::vector<std::pair<float, int>> ranked;
    for (int i : out) {
      const PointLight& l = scene.lights[i];
      float reach = influence_radius(att, l.radius);
      glm::vec3 q = glm::clamp(l.position, b.min, b.max);
      if (glm::distance(q, l.position) > reach) continue;
      float d2 = std::max(glm::dot(l.position - centre, l.position - centre), 1.0f);
      ranked.push_back({effective_radius(l.radius) / d2, i});
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](auto& a, auto& c) { return a.first > c.first; });
    out.clear();
    for (auto& [score, i] : ranked) out.push_back(i);
  }
  if (out.size() > max_lights) out.resize(max_lights);
  return out;
}

DrawLights per_object_lights(const Scene& scene, Attenuation att, const Bounds& b, const glm::vec3& camera,
                             size_t slots) {
  DrawLights d;
  d.got = select_lights(scene, LightMode::PerObject, att, b, camera, scene.lights.size());
  if (d.got.size() > slots) {
    d.dropped.assign(d.got.begin() + std::ptrdiff_t(slots), d.got.end());
    d.got.resize(slots);
  }
  return d;
}

}  // namespace lx::scene
