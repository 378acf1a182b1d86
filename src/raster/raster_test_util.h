// Test-only helpers: a shared headless context, small scenes built in code,
// a decoder over in-memory textures, pixel probes. Nothing in the library
// includes this.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "raster/context.h"
#include "raster/image.h"
#include "raster/renderer.h"
#include "scene/lighting.h"
#include "scene/texture_data.h"

namespace lx::raster::test {

// One EGL context for the whole test binary (creating one costs tens of ms).
inline Context& context() {
  static std::unique_ptr<Context> ctx = Context::headless();
  return *ctx;
}

// A square in the XY plane at z, centred on (cx, cy), facing +Z (or -Z when
// flipped), UVs 0..1 with v = 0 at the +Y edge (the image top).
inline scene::Mesh quad(float half, float z = 0.0f, bool facing_down = false, float cx = 0, float cy = 0) {
  scene::Mesh m;
  m.name = "quad";
  m.uvs.resize(1);
  const float c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (auto& p : c) {
    m.positions.push_back({cx + p[0] * half, cy + p[1] * half, z});
    m.normals.push_back({0, 0, facing_down ? -1.0f : 1.0f});
    m.uvs[0].push_back({(p[0] + 1) * 0.5f, (1 - p[1]) * 0.5f});
  }
  m.indices = facing_down ? std::vector<uint32_t>{0, 2, 1, 0, 3, 2} : std::vector<uint32_t>{0, 1, 2, 0, 2, 3};
  m.compute_bounds();
  return m;
}

inline int add_mesh(scene::Scene& s, scene::Mesh m) {
  s.meshes.push_back(std::move(m));
  return int(s.meshes.size()) - 1;
}
inline int add_material(scene::Scene& s, scene::Material m) {
  s.materials.push_back(std::move(m));
  return int(s.materials.size()) - 1;
}
inline void add_instance(scene::Scene& s, int mesh, int material, glm::mat4 t = glm::mat4(1.0f)) {
  s.instances.push_back({mesh, material, t, "test", false});
}
inline int add_texture(scene::Scene& s, const std::string& name) {
  scene::TextureHandle h;
  h.name = name;
  h.format = scene::TextureFormat::Dds;
  s.textures.push_back(std::move(h));
  return int(s.textures.size()) - 1;
}

inline scene::Material unlit(glm::vec3 colour) {
  scene::Material m;
  m.lighting = false;
  m.emissive = colour;
  return m;
}

// Looking straight down from `height`: pixel (x, y) sees world
// (x + .5 - w/2, h/2 - y - .5) with one world unit a pixel.
inline scene::Camera top_down(int w, int h, float height = 500.0f) {
  scene::Camera c;
  c.position = {0, 0, height};
  c.target = {0, 0, 0};
  c.up = {0, 1, 0};
  c.orthographic = true;
  c.ortho_height = float(h);
  c.near_plane = 1.0f;
  c.far_plane = 2000.0f;
  (void)w;
  return c;
}
inline glm::vec3 top_down_world(int w, int h, int x, int y) {
  return {float(x) + 0.5f - float(w) / 2, float(h) / 2 - float(y) - 0.5f, 0.0f};
}

inline RasterOptions small(int w = 320, int h = 180) {
  RasterOptions o;
  o.width = w;
  o.height = h;
  return o;
}

// A decoder over textures kept in memory; names it lacks throw like a
// missing file would.
struct MapDecoder {
  std::map<std::string, scene::TextureData> compressed, rgba;  // rgba: the keep_compressed=false answer
  int calls = 0;
  scene::TextureDecoder fn() {
    return [this](const scene::TextureHandle& h, bool keep_compressed) {
      ++calls;
      if (keep_compressed)
        if (auto it = compressed.find(h.name); it != compressed.end()) return it->second;
      if (auto it = rgba.find(h.name); it != rgba.end()) return it->second;
      throw Error("no such texture in the test decoder: " + h.name);
    };
  }
};

inline scene::TextureData solid_texture(uint32_t w, uint32_t h, glm::u8vec4 c) {
  scene::TextureData d;
  d.levels.push_back({w, h, std::vector<uint8_t>(size_t(w) * h * 4)});
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int k = 0; k < 4; ++k) d.levels[0].bytes[i * 4 + k] = c[k];
  return d;
}

inline glm::ivec4 pixel(const Image& img, int x, int y) {
  const uint8_t* p = img.at(uint32_t(x), uint32_t(y));
  return {p[0], p[1], p[2], p[3]};
}
inline glm::ivec3 rgb(const Image& img, int x, int y) { return glm::ivec3(pixel(img, x, y)); }
inline glm::ivec3 bytes(glm::vec3 c) { return {scene::to_byte(c.r), scene::to_byte(c.g), scene::to_byte(c.b)}; }
inline int max_diff(glm::ivec3 a, glm::ivec3 b) {
  glm::ivec3 d = glm::abs(a - b);
  return std::max(d.x, std::max(d.y, d.z));
}
inline double mean_luma(const Image& img) {
  double sum = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 4)
    sum += 0.2126 * img.pixels[i] + 0.7152 * img.pixels[i + 1] + 0.0722 * img.pixels[i + 2];
  return sum / double(img.pixels.size() / 4);
}
inline std::string str(glm::ivec3 v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%d,%d,%d)", v.x, v.y, v.z);
  return buf;
}

}  // namespace lx::raster::test
