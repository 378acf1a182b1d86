// The scene as the tracer holds it: one Embree scene per placed mesh, one
// instance per placement (geometry ID = instance index), the materials with
// their decoded textures, and the intersection / occlusion filters that make
// alpha-tested texels transparent to every ray that should pass them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "scene/scene.h"
#include "scene/texture_data.h"
#include "trace/texture_cache.h"

namespace lx::trace {

struct MaterialInfo {
  scene::Material material;
  std::array<const Texture*, scene::kTextureSlots> textures{};  // nullptr: slot unused
  bool textured = false;  // any slot has a texture
  bool base_only = false;  // the base slot has one and no other slot does (surface_looks)
  bool alpha_test = false;
  // 0.5 log2(width x height) of each bound texture's top level: its part of
  // a lookup's level of detail (surface.h).
  std::array<float, scene::kTextureSlots> texel_lod{};
  bool blend = false;
  bool additive = false;  // blended with dst factor One: glows and flames, which cast no shadow
};

// What of a mesh's optional arrays can be used: those with one entry per
// vertex. Triangles whose indices are out of range, or whose corners are
// not finite, are given to Embree as degenerate and so are never hit.
struct MeshInfo {
  const scene::Mesh* mesh = nullptr;
  int uv_sets = 0;  // the leading sets that are complete
  bool normals = false, colors = false;
  // [set][triangle] for the complete UV sets: 0.5 log2(UV area / mesh
  // area), fill_uv_lod in surface.h.
  std::vector<std::vector<float>> uv_lod;
};

struct InstanceInfo {
  const scene::Mesh* mesh = nullptr;  // nullptr: skipped (bad index, degenerate transform)
  const MeshInfo* info = nullptr;
  int material = 0;                   // into TraceScene::materials (the last one is the default)
  glm::mat4 to_world{1.0f};
  glm::mat3 normal_to_world{1.0f};  // inverse transpose, for shading normals
  float winding = 1.0f;  // -1 for a mirroring transform, which turns the front faces over (as GL does)
  // Texel density from mesh to world units: -0.5 log2 of world area over
  // mesh area, which is |det|^(2/3).
  float lod_scale = 0.0f;
  scene::Bounds bounds;     // world
  // Coplanar layers (scene::Instance::overlay_of): an overlay is not in the
  // BVH; its base lists it, and a camera hit on the base composites it.
  bool overlay = false;
  std::vector<unsigned> overlays;
};

enum class RayKind : uint8_t { Primary, Shadow, Bounce };

// What Embree hands the filters: the context must be the first member.
struct RayContext {
  RTCIntersectContext embree;
  const struct TraceScene* scene = nullptr;
  RayKind kind = RayKind::Primary;
  // Ray-cone footprint: width at the origin and growth per unit of distance,
  // for the texture level the alpha test samples.
  float cone_width = 0.0f, cone_spread = 0.0f;
};

inline void init_context(RayContext& c, const TraceScene* s, RayKind kind, float width, float spread) {
  rtcInitIntersectContext(&c.embree);
  c.scene = s;
  c.kind = kind;
  c.cone_width = width;
  c.cone_spread = spread;
}

struct TraceScene {
  TraceScene(const scene::Scene& scene, const scene::TextureDecoder& decoder);
  ~TraceScene();
  TraceScene(const TraceScene&) = delete;
  TraceScene& operator=(const TraceScene&) = delete;

  const scene::Scene& source;
  std::vector<MaterialInfo> materials;
  std::vector<MeshInfo> meshes;  // by mesh index
  std::vector<InstanceInfo> instances;
  TextureCache textures;
  std::vector<std::string> warnings;
  size_t triangles = 0;  // over valid instances

  RTCDevice device = nullptr;
  RTCScene root = nullptr;
  std::vector<RTCScene> mesh_scenes;  // by mesh index, nullptr when unused

 private:
  void build(const scene::Scene& scene, const scene::TextureDecoder& decoder);
  void release();
};

// Material lookup as the filters and shading do it.
inline const MaterialInfo& material_of(const TraceScene& s, unsigned instance) {
  return s.materials[s.instances[instance].material];
}

}  // namespace lx::trace
