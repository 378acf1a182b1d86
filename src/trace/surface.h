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

#include <glm/glm.hpp>

#include "scene/lighting.h"
#include "trace/trace_scene.h"

namespace lx::trace {

// One triangle of a mesh and barycentric weights on it.
struct TrianglePoint {
  const MeshInfo* info = nullptr;
  const scene::Mesh* mesh = nullptr;
  uint32_t i0 = 0, i1 = 0, i2 = 0;
  float b0 = 1.0f, b1 = 0.0f, b2 = 0.0f;
  glm::vec3 mesh_normal{0.0f};  // cross(p1 - p0, p2 - p0) in mesh space, as wound

  // Its length, twice the triangle's area: only texture lookups need it, so
  // it is not paid for at every hit.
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
  unsigned instance = 0;
  TrianglePoint tri;
  const InstanceInfo* inst = nullptr;
  const MaterialInfo* material = nullptr;
  glm::vec3 position{0.0f};
  glm::vec3 geo_normal{0.0f, 0.0f, 1.0f};  // unit, turned to face the ray's origin
  glm::vec3 normal{0.0f, 0.0f, 1.0f};      // shading normal, unit: the mesh's (not turned on back faces), else geo_normal
  bool back_face = false;                  // the ray met the clockwise side
  bool has_color = false;
  glm::vec4 vertex_color{1.0f};
  // Footprint of the ray on the surface: the cone width at the hit over
  // |cos| of the incidence angle (world units).
  float footprint = 0.0f;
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

// Level of detail for one texture: log2(texels per footprint).
float texture_lod(const TrianglePoint& tri, float area_scale, const Texture& tex, int uv_set, float footprint);

// Steps 1 and 2 (base with diffuse alpha, dark map).
glm::vec4 base_color(const MaterialInfo& m, const TrianglePoint& tri, float area_scale, float footprint,
                     float diffuse_alpha);

bool alpha_test_passes(scene::CompareFunc f, float alpha, float threshold);

// What the alpha test sees at a hit: computed by the filters without a
// full SurfacePoint. `footprint` as in SurfacePoint.
float hit_alpha(const MaterialInfo& m, const TrianglePoint& tri, float area_scale, float footprint);

struct SurfaceLook {
  scene::SurfaceColors colors;
  glm::vec4 color{1.0f};  // after the dark, detail and decal maps; a = alpha for blending
  glm::vec3 glow{0.0f};
};
SurfaceLook surface_look(const SurfacePoint& sp);
void surface_look(SurfaceLook& out, const SurfacePoint& sp);  // in place, as surface_point's

}  // namespace lx::trace
