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
  uint32_t i0, i1, i2;
  float b0, b1, b2;
  glm::vec3 mesh_normal;  // cross(p1 - p0, p2 - p0) in mesh space, as wound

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
  glm::vec4 color;  // after the dark, detail and decal maps; a = alpha for blending
  glm::vec3 glow;
};
static_assert(std::is_trivially_default_constructible_v<SurfacePoint> &&
              std::is_trivially_default_constructible_v<SurfaceLook>);
SurfaceLook surface_look(const SurfacePoint& sp);
void surface_look(SurfaceLook& out, const SurfacePoint& sp);  // in place, as surface_point's

}  // namespace lx::trace
