// Generated scenes for the tracer's tests and benchmarks (header only; the
// library does not use it): quads, boxes, bumpy blobs, and the penumbra,
// room and million-triangle scenes.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "scene/scene.h"
#include "scene/texture_data.h"
#include "trace/trace.h"

namespace lx::trace::testing {

// A rectangle from `origin` spanned by u and v, facing cross(u, v), with
// UVs (0,0) at origin and (1,1) at origin + u + v.
inline scene::Mesh quad(const glm::vec3& origin, const glm::vec3& u, const glm::vec3& v, std::string name = "quad") {
  scene::Mesh m;
  m.name = std::move(name);
  m.positions = {origin, origin + u, origin + u + v, origin + v};
  glm::vec3 n = glm::normalize(glm::cross(u, v));
  m.normals = {n, n, n, n};
  m.uvs = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.compute_bounds();
  return m;
}

// A closed box; faces outward, or inward for a room seen from inside.
inline scene::Mesh box(const glm::vec3& lo, const glm::vec3& hi, bool inward = false, std::string name = "box") {
  scene::Mesh m;
  m.name = std::move(name);
  auto face = [&](glm::vec3 o, glm::vec3 u, glm::vec3 v) {
    if (inward) std::swap(u, v);
    glm::vec3 n = glm::normalize(glm::cross(u, v));
    auto base = static_cast<uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), {o, o + u, o + u + v, o + v});
    m.normals.insert(m.normals.end(), {n, n, n, n});
    if (m.uvs.empty()) m.uvs.resize(1);
    m.uvs[0].insert(m.uvs[0].end(), {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  };
  glm::vec3 e = hi - lo;
  glm::vec3 X(e.x, 0, 0), Y(0, e.y, 0), Z(0, 0, e.z);
  face(lo, Y, X);           // bottom, -z
  face(lo + Z, X, Y);       // top, +z
  face(lo, X, Z);           // -y
  face(lo + Y, Z, X);       // +y
  face(lo, Z, Y);           // -x
  face(lo + X, Y, Z);       // +x
  m.compute_bounds();
  return m;
}

// A UV sphere with a radial bump, `rings` x `segments` quads.
inline scene::Mesh blob(float radius, int rings, int segments, float bump, std::string name = "blob") {
  scene::Mesh m;
  m.name = std::move(name);
  for (int i = 0; i <= rings; ++i) {
    float th = 3.14159265f * i / rings;
    for (int j = 0; j <= segments; ++j) {
      float ph = 2.0f * 3.14159265f * j / segments;
      glm::vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      float r = radius * (1.0f + bump * std::sin(5.0f * th) * std::sin(4.0f * ph));
      m.positions.push_back(n * r);
      m.normals.push_back(n);
    }
  }
  m.uvs.resize(1);
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) m.uvs[0].push_back({float(j) / segments, float(i) / rings});
  auto at = [&](int i, int j) { return static_cast<uint32_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  m.compute_bounds();
  return m;
}

inline int add_mesh(scene::Scene& s, scene::Mesh m) {
  s.meshes.push_back(std::move(m));
  return static_cast<int>(s.meshes.size() - 1);
}
inline int add_material(scene::Scene& s, scene::Material m) {
  s.materials.push_back(std::move(m));
  return static_cast<int>(s.materials.size() - 1);
}
inline void place(scene::Scene& s, int mesh, int material, const glm::mat4& t = glm::mat4(1.0f), std::string src = {}) {
  scene::Instance in;
  in.mesh = mesh;
  in.material = material;
  in.transform = t;
  in.source = std::move(src);
  s.instances.push_back(in);
}

inline scene::PointLight light(const glm::vec3& p, const glm::vec3& colour, float radius, float emitter) {
  scene::PointLight l;
  l.position = p;
  l.color = colour;
  l.radius = radius;
  l.emitter_radius = emitter;
  return l;
}

// Textures made in memory: the decoder looks the handle's name up.
struct MemoryTextures {
  std::map<std::string, scene::TextureData> by_name;

  int add(scene::Scene& s, const std::string& name, uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba) {
    scene::TextureData d;
    d.levels.push_back({w, h, rgba});
    by_name[name] = std::move(d);
    scene::TextureHandle t;
    t.name = name;
    s.textures.push_back(std::move(t));
    return static_cast<int>(s.textures.size() - 1);
  }
  scene::TextureDecoder decoder() const {
    return [this](const scene::TextureHandle& h, bool) {
      auto it = by_name.find(h.name);
      if (it == by_name.end()) throw Error("no such texture " + h.name);
      return it->second;
    };
  }
};

// Penumbra scene: a floor at z = 0, a plate over x < 0 at z = 200 facing
// down, one light of emitter radius `r` at (0, 0, 400). The shadow edge runs
// along x = 0 with a penumbra 2r wide; an orthographic camera looks down at
// [-view/2, view/2] in x, its near plane below the plate.
inline scene::Scene penumbra_scene(float r, float view = 128.0f) {
  scene::Scene s;
  s.environment.ambient = glm::vec3(0.0f);
  s.environment.sun_color = glm::vec3(0.0f);
  int floor = add_mesh(s, quad({-2000, -2000, 0}, {4000, 0, 0}, {0, 4000, 0}, "floor"));
  int plate = add_mesh(s, quad({-2000, -2000, 200}, {0, 4000, 0}, {2000, 0, 0}, "plate"));
  int mat = add_material(s, scene::Material{});
  place(s, floor, mat);
  place(s, plate, mat);
  s.lights.push_back(light({0, 0, 400}, glm::vec3(0.3f), 2000.0f, r));
  s.camera.position = {0, 0, 1000};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.orthographic = true;
  s.camera.ortho_height = view * 36.0f / 64.0f;
  s.camera.near_plane = 900.0f;
  s.camera.far_plane = 2000.0f;
  return s;
}

// A room seen from inside (4096 x 4096 x 1024, walls facing in) holding
// bumpy blobs, lit by `lights` sphere lights under the ceiling.
inline scene::Scene room_scene(int blobs_per_side = 6, int rings = 48, int lights = 4) {
  scene::Scene s;
  s.environment.ambient = glm::vec3(0.1f);
  s.environment.sun_color = glm::vec3(0.0f);
  int room = add_mesh(s, box({-2048, -2048, 0}, {2048, 2048, 1024}, true, "room"));
  int b = add_mesh(s, blob(120.0f, rings, 2 * rings, 0.15f));
  int wall = add_material(s, scene::Material{});
  scene::Material red;
  red.diffuse = red.ambient = {0.9f, 0.3f, 0.2f};
  int blobm = add_material(s, red);
  place(s, room, wall);
  for (int i = 0; i < blobs_per_side; ++i)
    for (int j = 0; j < blobs_per_side; ++j) {
      glm::vec3 c(-1800.0f + 3600.0f * (i + 0.5f) / blobs_per_side, -1800.0f + 3600.0f * (j + 0.5f) / blobs_per_side,
                  150.0f + 100.0f * ((i + j) % 3));
      place(s, b, blobm, glm::translate(glm::mat4(1.0f), c));
    }
  for (int k = 0; k < lights; ++k) {
    float a = 6.2831853f * k / lights;
    s.lights.push_back(light({1200.0f * std::cos(a), 1200.0f * std::sin(a), 900.0f}, {1.0f, 0.9f, 0.7f}, 1200.0f, 16.0f));
  }
  s.camera.position = {-1900, -1900, 700};
  s.camera.target = {0, 0, 200};
  s.camera.fov_degrees = 70.0f;
  return s;
}

// About a million triangles: 20 x 20 placements of one ~2,500-triangle
// blob would be instancing; this one has distinct meshes (each placement
// its own mesh) so the BVHs hold the full count.
inline scene::Scene million_scene() {
  scene::Scene s = room_scene(0, 8, 4);
  int blobm = add_material(s, scene::Material{});
  const int side = 10;  // 100 blobs of 100 x 50 x 2 = 10,000 triangles
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      int m = add_mesh(s, blob(150.0f, 50, 100, 0.1f + 0.01f * ((i * side + j) % 7), "blob"));
      glm::vec3 c(-1800.0f + 3600.0f * (i + 0.5f) / side, -1800.0f + 3600.0f * (j + 0.5f) / side, 200.0f);
      place(s, m, blobm, glm::translate(glm::mat4(1.0f), c));
    }
  return s;
}

// Test helpers on results.
inline glm::ivec3 px(const TraceResult& r, int x, int y) {
  const uint8_t* p = r.rgba8.data() + (static_cast<size_t>(y) * r.color.width + x) * 4;
  return {p[0], p[1], p[2]};
}
inline float red(const TraceResult& r, int x, int y) { return r.color.at(x, y)[0]; }

inline TraceOptions small(int w = 64, int h = 36) {
  TraceOptions o;
  o.width = w;
  o.height = h;
  o.spp = 1;
  o.light_samples = 8;
  return o;
}

}  // namespace lx::trace::testing
