// A ray's hit turned into what shading needs: position, normals, vertex
// colour, and the material's textures combined in the order the game's
// shader uses (FORMATS.md 3.4):
//
//   colour    = base texture, its alpha times the diffuse alpha (vertex or material)
//   colour   *= dark map (rgba)
//   alpha test (materials with AlphaMode::Test)
//   colour.rgb *= detail map * 2
//   colour.rgb  = mix(colour.rgb, decal.rgb, decal.a) for each decal slot
//   ... lighting (lighting.h) ...
//   + glow map rgb
//
// The alpha test in the Embree filters and the colour in shading use the
// same functions, at the same texture level.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include <glm/glm.hpp>

#include "scene/lighting.h"
#include "trace/trace_scene.h"

namespace lx::trace {

// One triangle of a mesh and barycentric weights on it.
// TrianglePoint, SurfacePoint and SurfaceLook have no member initializers:
// a packet keeps arrays of them unconstructed (zeroing 16 of each cost 3 KB
// of stores a packet), and triangle_point, surface_point and surface_look
// write every field.
struct TrianglePoint {
  const MeshInfo* info;
  const scene::Mesh* mesh;
  uint32_t prim;
  uint32_t i0, i1, i2;
  float b0, b1, b2;
  glm::vec3 mesh_normal;  // cross(p1 - p0, p2 - p0) in mesh space, as wound

  // Its length, twice the triangle's area: only the alpha-test filter needs
  // it (for the incidence angle), so it is not paid for at every hit.
  float mesh_area2() const { return std::sqrt(glm::dot(mesh_normal, mesh_normal)); }

  template <class T>
  T lerp(const std::vector<T>& v) const {
    return v[i0] * b0 + v[i1] * b1 + v[i2] * b2;
  }
};

// From Embree's primitive ID and barycentrics (u weights vertex 1, v vertex 2).
TrianglePoint triangle_point(const MeshInfo& mesh, unsigned prim, float u, float v);
// The same, written in place (see surface_point's in-place form).
void triangle_point(TrianglePoint& out, const MeshInfo& mesh, unsigned prim, float u, float v);

struct SurfacePoint {
  unsigned instance;
  TrianglePoint tri;
  const InstanceInfo* inst;
  const MaterialInfo* material;
  glm::vec3 position;
  glm::vec3 geo_normal;  // unit, turned to face the ray's origin
  glm::vec3 normal;      // shading normal, unit: the mesh's (not turned on back faces), else geo_normal
  bool back_face;        // the ray met the clockwise side
  bool has_color;
  glm::vec4 vertex_color;  // 1 without vertex colours
  // Footprint of the ray on the surface: the cone width at the hit over
  // |cos| of the incidence angle (world units).
  float footprint;
};

SurfacePoint surface_point(const TraceScene& s, unsigned instance, unsigned prim, float u, float v,
                           const glm::vec3& ray_dir, float cone_width_at_hit);
// The same, written into `out` field by field, for callers that keep
// surface points in an array (no temporary to copy).
void surface_point(SurfacePoint& out, const TraceScene& s, unsigned instance, unsigned prim, float u, float v,
                   const glm::vec3& ray_dir, float cone_width_at_hit);
// surface_point in two halves, for a packet's lanes: the fetches and
// transforms of every lane, then the normalisations of every lane, so that
// each loop's lanes are short independent chains the CPU runs side by side.
// Between the two the normals are not unit yet.
void surface_point_begin(SurfacePoint& out, const TraceScene& s, unsigned instance, unsigned prim, float u, float v);
void surface_point_end(SurfacePoint& sp, const glm::vec3& ray_dir, float cone_width_at_hit);

// The point slightly off the surface on the side `towards` points to, for
// rays leaving it.
glm::vec3 offset_origin(const SurfacePoint& sp, const glm::vec3& towards);

// Texture level of detail, log2(texels per footprint) (Akenine-Moeller et
// al., "Texture Level of Detail Strategies for Real-Time Ray Tracing",
// 2019), as a sum of logarithms that each belong to one thing:
//
//   lod = log2(footprint) + InstanceInfo::lod_scale     the hit's `lod_base`
//       + MeshInfo::uv_lod[set][triangle]                UV units per mesh unit
//       + MaterialInfo::texel_lod[slot]                  texels per UV unit
//
// so that a hit computes one logarithm, and the per-triangle part (a cross
// product, a square root, a division and a logarithm at every textured hit,
// a sixth of the shading instructions of the sample hall's primary rays) is
// computed once, when the scene is built. A triangle whose UV or mesh area
// is zero or not finite has NaN there, which sample_texture takes as level 0.
void fill_uv_lod(MeshInfo& info);

// log2 for levels of detail, within 2e-5 of std::log2 on normal floats:
// the exponent's bits and a least-squares polynomial in the mantissa. Inline:
// libm's log2f is a call through the PLT. Zero, denormals, infinities and
// NaN go to std::log2.
inline float lod_log2(float x) {
  if (!(x >= 1.17549435e-38f) || !(x <= 3.40282347e38f)) return std::log2(x);
  uint32_t bits;
  std::memcpy(&bits, &x, 4);
  float e = static_cast<float>(static_cast<int>(bits >> 23) - 127);
  uint32_t mbits = (bits & 0x007fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &mbits, 4);
  float t = m - 1.0f;  // log2(1 + t) for t in [0, 1)
  float p = 0.045265503f;
  p = p * t - 0.19351040f;
  p = p * t + 0.41524097f;
  p = p * t - 0.70886385f;
  p = p * t + 1.4418797f;
  return e + p * t;
}

// The level of detail of the texture in `slot` at a hit (the sum above):
// what every lookup uses. NaN where the triangle has no area in UV or
// mesh space; 0 for a mesh without UVs.
// A binding naming a set the mesh lacks falls back to set 0; -1: the mesh
// has none.
inline int uv_set_of(const MeshInfo& info, int set) {
  int n = info.uv_sets;
  return n == 0 ? -1 : (set >= 0 && set < n) ? set : 0;
}
inline int uv_set_of(const TrianglePoint& tri, int set) { return uv_set_of(*tri.info, set); }
// The sum for UV set `set` (uv_set_of's, not -1).
inline float texture_lod_in(const TrianglePoint& tri, int set, float lod_base, const MaterialInfo& m,
                            scene::TextureSlot slot) {
  return lod_base + tri.info->uv_lod[static_cast<size_t>(set)][tri.prim] + m.texel_lod[static_cast<size_t>(slot)];
}
inline float texture_lod(const TrianglePoint& tri, float lod_base, const MaterialInfo& m, scene::TextureSlot slot) {
  int set = uv_set_of(tri, m.material.slot(slot).uv_set);
  return set < 0 ? 0.0f : texture_lod_in(tri, set, lod_base, m, slot);
}

// Steps 1 and 2 (base with diffuse alpha, dark map). `lod_base` as above.
glm::vec4 base_color(const MaterialInfo& m, const TrianglePoint& tri, float lod_base, float diffuse_alpha);

bool alpha_test_passes(scene::CompareFunc f, float alpha, float threshold);

// What the alpha test sees at a hit: computed by the filters without a
// full SurfacePoint. `lod_base` as above.
float hit_alpha(const MaterialInfo& m, const TrianglePoint& tri, float lod_base);

struct SurfaceLook {
  scene::SurfaceColors colors;
  glm::vec4 color;  // after the dark, detail and decal maps; a = alpha for blending
  glm::vec3 glow;
};
static_assert(std::is_trivially_default_constructible_v<SurfacePoint> &&
              std::is_trivially_default_constructible_v<SurfaceLook>);
SurfaceLook surface_look(const SurfacePoint& sp);
void surface_look(SurfaceLook& out, const SurfacePoint& sp);  // in place, as surface_point's
// surface_look(look[k], sp[k]) for the lanes `active` marks, the same values:
// lanes whose material has a base texture alone read it together, per run of
// lanes with one material (sample_texture_lanes), the others one by one.
void surface_looks(SurfaceLook* look, const SurfacePoint* sp, const bool* active, int count);

}  // namespace lx::trace
