// The engine-neutral scene: what a cell becomes, and all that a renderer
// gets. Plain data only: no TES3 names, no GL, no Embree. Meshes are shared
// by the instances that place them; textures are handles whose acquire
// callback opens a stream, so nothing is decoded while the scene is built
// and each renderer decides when and how to decode.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace lx::scene {

struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};

  bool empty() const { return min.x > max.x; }
  void add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void add(const Bounds& b) {
    if (!b.empty()) {
      add(b.min);
      add(b.max);
    }
  }
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 extent() const { return max - min; }
  // The box of the eight transformed corners.
  Bounds transformed(const glm::mat4& m) const;
};

struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;            // empty or one per vertex
  std::vector<glm::vec4> colors;             // empty or one per vertex, RGBA 0..1
  std::vector<std::vector<glm::vec2>> uvs;   // UV sets, each one per vertex; v = 0 at the image top
  std::vector<uint32_t> indices;             // triangles, counter-clockwise front faces
  Bounds bounds;                             // of positions, in mesh space

  size_t triangle_count() const { return indices.size() / 3; }
  void compute_bounds();
};

enum class TextureFormat { Unknown, Dds, Tga, Bmp, Png };

// A texture as a name and a way to open its bytes. The callback may be
// called from any thread, any number of times; it returns nullptr when the
// bytes cannot be had (the renderer then shows its placeholder).
struct TextureHandle {
  std::string name;  // normalised path, e.g. "textures\tx_wood.dds"
  TextureFormat format = TextureFormat::Unknown;
  std::function<std::unique_ptr<std::istream>()> acquire;
};

enum class TextureSlot { Base, Dark, Detail, Gloss, Glow, Bump, Decal0, Decal1, Decal2, Decal3, Count };
constexpr size_t kTextureSlots = static_cast<size_t>(TextureSlot::Count);

struct TextureBinding {
  int texture = -1;  // index into Scene::textures, -1 none
  int uv_set = 0;
  bool wrap_s = true, wrap_t = true;
  bool mipmaps = true;  // false for the nearest/bilerp filters without mips
  bool linear = true;   // false for nearest filtering
};

enum class AlphaMode { Opaque, Test, Blend };
enum class BlendFactor { One, Zero, SrcColor, InvSrcColor, DstColor, InvDstColor, SrcAlpha, InvSrcAlpha, DstAlpha, InvDstAlpha, SrcAlphaSaturate };
enum class CompareFunc { Always, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Never };
// How vertex colours enter lighting (NiVertexColorProperty).
enum class VertexColorMode { Ignore, Emissive, AmbientDiffuse };

struct Material {
  std::string name;
  glm::vec3 ambient{1.0f}, diffuse{1.0f}, specular{0.0f}, emissive{0.0f};
  float alpha = 1.0f;
  float glossiness = 0.0f;
  bool specular_enabled = false;
  std::array<TextureBinding, kTextureSlots> textures{};

  AlphaMode alpha_mode = AlphaMode::Opaque;
  CompareFunc alpha_test = CompareFunc::GreaterEqual;
  float alpha_threshold = 0.5f;  // 0..1
  BlendFactor src_blend = BlendFactor::SrcAlpha, dst_blend = BlendFactor::InvSrcAlpha;
  bool sort = true;  // blended objects drawn back to front unless false

  VertexColorMode vertex_colors = VertexColorMode::AmbientDiffuse;
  bool lighting = true;  // false: emissive only
  bool two_sided = false;
  bool depth_test = true, depth_write = true;
  bool wireframe = false;

  const TextureBinding& slot(TextureSlot s) const { return textures[static_cast<size_t>(s)]; }
  TextureBinding& slot(TextureSlot s) { return textures[static_cast<size_t>(s)]; }
};

struct Instance {
  int mesh = -1;
  int material = -1;
  glm::mat4 transform{1.0f};  // mesh space to world space
  std::string source;         // what placed it (a reference ID), for messages
  bool placeholder = false;   // stands in for a missing model
  // A coplanar layer over instance `overlay_of` (terrain texture layers):
  // same transform, a mesh with the same positions and triangles, a
  // blended material. Drawn after its base in scene order; a renderer that
  // cannot draw coincident surfaces (the ray tracer) composites it at each
  // hit on the base, at the same triangle and barycentrics. -1: none.
  int overlay_of = -1;
  int object = -1;  // index into Scene::objects: what this instance is part of, -1 none
};

// Camera-facing sprites at one moment (a NIF particle system): plain data
// that no renderer draws as it is; scene::bake_particles (particles.h) turns
// them into quads for a camera, as ordinary meshes and instances.
struct Particles {
  int material = -1;
  glm::mat4 transform{1.0f};  // particle space to world space
  std::vector<glm::vec3> positions;
  std::vector<float> sizes;    // half the side of each square, particle-space units
  std::vector<glm::vec4> colors;  // RGBA 0..1, one per particle
  std::string source;          // what placed it (a reference ID), for messages
};

struct LightFlags {
  bool negative = false;
  bool flicker = false, flicker_slow = false;
  bool pulse = false, pulse_slow = false;
  bool off_by_default = false;
  bool fire = false;
  bool operator==(const LightFlags&) const = default;
};

struct PointLight {
  std::string name;
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};     // 0..1; a negative light keeps its colour and sets flags.negative
  float radius = 16.0f;      // attenuation radius in world units
  float emitter_radius = 8.0f;  // the light's size, for the ray tracer
  LightFlags flags;
  // Debug and glow overrides (renderer options may scale them globally).
  std::optional<float> glow_radius, glow_strength;
  int object = -1;  // index into Scene::objects, -1 none
  // Every field: a viewer restarts its trace when a light differs at all.
  bool operator==(const PointLight&) const = default;
};

struct Environment {
  bool interior = true;
  glm::vec3 ambient{0.2f};
  glm::vec3 sun_color{0.0f};
  glm::vec3 sun_direction{-1.0f, 0.785f, 0.785f};  // towards the light, world space
  bool fog = false;
  glm::vec3 fog_color{0.0f};
  float fog_start = 0.0f, fog_end = 7168.0f;
  // Water plane height when the cell has water.
  std::optional<float> water_height;
};

struct Camera {
  glm::vec3 position{0.0f};
  glm::vec3 target{0.0f, 1.0f, 0.0f};
  glm::vec3 up{0.0f, 0.0f, 1.0f};  // Morrowind is Z-up
  float fov_degrees = 60.0f;       // vertical
  bool orthographic = false;
  float ortho_height = 1000.0f;    // world units visible vertically, orthographic only
  float near_plane = 1.0f, far_plane = 20000.0f;
  bool operator==(const Camera&) const = default;
};

// One placed thing that instances and lights belong to (a cell reference,
// a terrain block), for tools that map what they show back to its source:
// the exporter's node names and extras. The scene gives the tags no
// meaning; the builder says what they are (tes3/cell_builder.h).
struct Object {
  std::string name;
  std::vector<std::pair<std::string, std::string>> tags;
};

struct Scene {
  std::string name;
  std::vector<Object> objects;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<TextureHandle> textures;
  std::vector<Instance> instances;
  std::vector<PointLight> lights;
  std::vector<Particles> particles;  // not yet baked into instances
  Environment environment;
  Camera camera;

  // World bounds of every instance.
  Bounds bounds() const;
  size_t triangle_count() const;  // over instances
};

}  // namespace lx::scene
