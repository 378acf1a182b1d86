#include "raster/demo_scene.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace lx::raster {

namespace {

// A small deterministic generator (the scene must be the same everywhere).
struct Rng {
  uint32_t s;
  float next() {
    s ^= s << 13, s ^= s >> 17, s ^= s << 5;
    return float(s & 0xFFFFFF) / float(0x1000000);
  }
  float range(float a, float b) { return a + (b - a) * next(); }
};

// A unit box (-1..1), 24 vertices so that each face has its own normal.
scene::Mesh unit_box() {
  scene::Mesh m;
  m.name = "demo box";
  m.uvs.resize(1);
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::vec3 n = axes[a] * float(sign);
      glm::vec3 u = axes[(a + 1) % 3], v = axes[(a + 2) % 3];
      if (sign < 0) std::swap(u, v);  // keep the faces counter-clockwise from outside
      uint32_t base = uint32_t(m.positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (auto& c : corners) {
        m.positions.push_back(n + u * c[0] + v * c[1]);
        m.normals.push_back(n);
        m.uvs[0].push_back({(c[0] + 1) * 0.5f, (1 - c[1]) * 0.5f});
      }
      for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
  m.compute_bounds();
  return m;
}

// A unit square in XY (0..1), facing +Z, UVs repeating `repeat` times.
scene::Mesh unit_quad(float repeat) {
  scene::Mesh m;
  m.name = "demo quad";
  m.uvs.resize(1);
  const float c[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (auto& p : c) {
    m.positions.push_back({p[0], p[1], 0});
    m.normals.push_back({0, 0, 1});
    m.uvs[0].push_back({p[0] * repeat, (1 - p[1]) * repeat});
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  m.compute_bounds();
  return m;
}

scene::Material textured(const std::string& name, int texture) {
  scene::Material m;
  m.name = name;
  m.slot(scene::TextureSlot::Base).texture = texture;
  return m;
}

}  // namespace

scene::Scene demo_hall(const DemoHallOptions& o) {
  scene::Scene s;
  s.name = "demo hall";
  for (const char* t : {"textures\\demo_floor.dds", "textures\\demo_wall.dds", "textures\\demo_crate.dds"}) {
    scene::TextureHandle h;
    h.name = t;
    h.format = scene::TextureFormat::Dds;
    s.textures.push_back(std::move(h));
  }
  s.meshes.push_back(unit_quad(4.0f));
  s.meshes.push_back(unit_box());
  s.materials.push_back(textured("floor", 0));
  s.materials.push_back(textured("wall", 1));
  s.materials.push_back(textured("crate", 2));

  float half = o.size * 0.5f, tile = o.size / float(std::max(o.floor_tiles, 1));
  for (int y = 0; y < o.floor_tiles; ++y)
    for (int x = 0; x < o.floor_tiles; ++x) {
      glm::mat4 t = glm::translate(glm::mat4(1.0f), {-half + x * tile, -half + y * tile, 0.0f});
      s.instances.push_back({0, 0, glm::scale(t, {tile, tile, 1.0f}), "floor", false});
    }
  float wall_h = 768.0f, piece = o.size / float(std::max(o.wall_pieces, 1));
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < o.wall_pieces; ++i) {
      float along = -half + (i + 0.5f) * piece;
      glm::vec3 c = side == 0 ? glm::vec3(along, -half, wall_h / 2) : side == 1 ? glm::vec3(along, half, wall_h / 2)
                  : side == 2 ? glm::vec3(-half, along, wall_h / 2) : glm::vec3(half, along, wall_h / 2);
      glm::vec3 ext = side < 2 ? glm::vec3(piece / 2, 16, wall_h / 2) : glm::vec3(16, piece / 2, wall_h / 2);
      s.instances.push_back({1, 1, glm::scale(glm::translate(glm::mat4(1.0f), c), ext), "wall", false});
    }
  Rng rng{o.seed * 2654435761u + 1};
  for (int i = 0; i < o.crates; ++i) {
    float e = rng.range(32, 96);
    glm::vec3 c(rng.range(-half * 0.9f, half * 0.9f), rng.range(-half * 0.9f, half * 0.9f), e);
    glm::mat4 t = glm::rotate(glm::translate(glm::mat4(1.0f), c), rng.range(0, 3.14159f), {0, 0, 1});
    s.instances.push_back({1, 2, glm::scale(t, glm::vec3(e)), "crate", false});
  }

  int per_side = int(std::ceil(std::sqrt(double(std::max(o.lights, 1)))));
  float cell = o.size / float(per_side);
  for (int i = 0; i < o.lights; ++i) {
    scene::PointLight l;
    l.name = "light " + std::to_string(i);
    float gx = float(i % per_side), gy = float(i / per_side);
    l.position = {-half + (gx + rng.range(0.2f, 0.8f)) * cell, -half + (gy + rng.range(0.2f, 0.8f)) * cell,
                  rng.range(96, 320)};
    l.radius = rng.range(128, 256);
    l.color = {rng.range(0.7f, 1.0f), rng.range(0.45f, 0.8f), rng.range(0.2f, 0.5f)};
    s.lights.push_back(l);
  }
  s.environment.interior = true;
  s.environment.ambient = glm::vec3(0.12f);
  s.environment.sun_color = glm::vec3(0.0f);
  s.camera.position = {-half * 0.8f, -half * 0.8f, 600.0f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.far_plane = o.size * 2.0f;
  return s;
}

scene::TextureDecoder demo_decoder() {
  return [](const scene::TextureHandle& h, bool) {
    constexpr uint32_t n = 256;
    scene::TextureData d;
    d.format = scene::PixelFormat::RGBA8;
    d.levels.push_back({n, n, std::vector<uint8_t>(n * n * 4)});
    int kind = h.name == "textures\\demo_floor.dds" ? 0 : h.name == "textures\\demo_wall.dds" ? 1
             : h.name == "textures\\demo_crate.dds" ? 2 : -1;
    if (kind < 0) throw Error("demo decoder: no texture '" + h.name + "'");
    for (uint32_t y = 0; y < n; ++y)
      for (uint32_t x = 0; x < n; ++x) {
        uint8_t* p = &d.levels[0].bytes[(y * n + x) * 4];
        float v;
        if (kind == 0) v = ((x / 32 + y / 32) % 2) ? 0.75f : 0.55f;              // flagstones
        else if (kind == 1) v = (y % 64 < 4 || (x + (y / 64) * 32) % 128 < 4) ? 0.35f : 0.7f;  // bricks
        else v = 0.6f + 0.2f * std::sin(float(x) * 0.3f + std::sin(float(y) * 0.05f) * 3.0f);  // wood grain
        p[0] = uint8_t(v * 255), p[1] = uint8_t(v * (kind == 2 ? 200 : 235)), p[2] = uint8_t(v * (kind == 2 ? 140 : 215));
        p[3] = 255;
      }
    return d;
  };
}

}  // namespace lx::raster
