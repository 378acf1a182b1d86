#include "trace/surface.h"

#include <algorithm>
#include <cmath>

#include "trace/clones.h"

namespace lx::trace {

namespace {


bool bound(const MaterialInfo& m, scene::TextureSlot slot) { return m.textures[static_cast<size_t>(slot)] != nullptr; }

// Where the texture in `slot`, which must be bound, is read at the point.
// Without UVs, texel (0, 0) of the top level.
struct Lookup {
  glm::vec2 uv;
  float lod;
};
inline Lookup lookup_of(const MaterialInfo& m, scene::TextureSlot slot, const TrianglePoint& tri, float lod_base) {
  const scene::TextureBinding& b = m.material.slot(slot);
  int set = uv_set_of(tri, b.uv_set);
  if (set < 0) return {glm::vec2(0.0f), 0.0f};
  return {tri.lerp(tri.mesh->uvs[static_cast<size_t>(set)]), b.mipmaps ? texture_lod_in(tri, set, lod_base, m, slot) : 0.0f};
}

glm::vec4 sample_bound(const MaterialInfo& m, scene::TextureSlot slot, const TrianglePoint& tri, float lod_base) {
  Lookup q = lookup_of(m, slot, tri, lod_base);
  return sample_texture(*m.textures[static_cast<size_t>(slot)], q.uv, q.lod, m.material.slot(slot));
}

float lod_base_of(const SurfacePoint& sp) { return lod_log2(sp.footprint) + sp.inst->lod_scale; }

}  // namespace

void triangle_point(TrianglePoint& t, const MeshInfo& info, unsigned prim, float u, float v) {
  t.info = &info;
  t.mesh = info.mesh;
  t.prim = prim;
  const scene::Mesh& mesh = *info.mesh;
  size_t k = static_cast<size_t>(prim) * 3;
  t.i0 = mesh.indices[k];
  t.i1 = mesh.indices[k + 1];
  t.i2 = mesh.indices[k + 2];
  t.b1 = u;
  t.b2 = v;
  t.b0 = 1.0f - u - v;
  const glm::vec3& p0 = mesh.positions[t.i0];
  t.mesh_normal = glm::cross(mesh.positions[t.i1] - p0, mesh.positions[t.i2] - p0);
}

TrianglePoint triangle_point(const MeshInfo& info, unsigned prim, float u, float v) {
  TrianglePoint t;
  triangle_point(t, info, prim, u, v);
  return t;
}

void fill_uv_lod(MeshInfo& info) {
  const scene::Mesh& mesh = *info.mesh;
  const size_t nt = mesh.indices.size() / 3, nv = mesh.positions.size();
  info.uv_lod.assign(static_cast<size_t>(info.uv_sets), std::vector<float>(nt, std::nanf("")));
  for (size_t t = 0; t < nt; ++t) {
    uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
    if (a >= nv || b >= nv || c >= nv) continue;  // never hit (trace_scene.cpp)
    const glm::vec3& p0 = mesh.positions[a];
    float mesh_area2 = glm::length(glm::cross(mesh.positions[b] - p0, mesh.positions[c] - p0));
    for (int s = 0; s < info.uv_sets; ++s) {
      const auto& uv = mesh.uvs[static_cast<size_t>(s)];
      glm::vec2 e1 = uv[b] - uv[a], e2 = uv[c] - uv[a];
      float uv_area2 = std::abs(e1.x * e2.y - e1.y * e2.x);
      float ratio = uv_area2 / mesh_area2;
      if (uv_area2 > 0.0f && mesh_area2 > 0.0f && std::isfinite(ratio) && ratio > 0.0f)
        info.uv_lod[static_cast<size_t>(s)][t] = 0.5f * std::log2(ratio);
    }
  }
}

LX_AVX2_CLONE
glm::vec4 base_color(const MaterialInfo& m, const TrianglePoint& tri, float lod_base, float diffuse_alpha) {
  using scene::TextureSlot;
  glm::vec4 c(1.0f);
  if (bound(m, TextureSlot::Base)) c = sample_bound(m, TextureSlot::Base, tri, lod_base);
  c.a *= diffuse_alpha;
  if (bound(m, TextureSlot::Dark)) c *= sample_bound(m, TextureSlot::Dark, tri, lod_base);
  return c;
}

bool alpha_test_passes(scene::CompareFunc f, float a, float ref) {
  using scene::CompareFunc;
  switch (f) {
    case CompareFunc::Always: return true;
    case CompareFunc::Less: return a < ref;
    case CompareFunc::Equal: return a == ref;
    case CompareFunc::LessEqual: return a <= ref;
    case CompareFunc::Greater: return a > ref;
    case CompareFunc::NotEqual: return a != ref;
    case CompareFunc::GreaterEqual: return a >= ref;
    case CompareFunc::Never: return false;
  }
  return true;
}

float hit_alpha(const MaterialInfo& m, const TrianglePoint& tri, float lod_base) {
  glm::vec4 vc(1.0f);
  bool has_vc = tri.info->colors;
  if (has_vc) vc = tri.lerp(tri.mesh->colors);
  scene::SurfaceColors colors = scene::surface_colors(m.material, has_vc ? &vc : nullptr);
  return base_color(m, tri, lod_base, colors.alpha).a;
}

LX_AVX2_CLONE
void surface_point_begin(SurfacePoint& sp, const TraceScene& s, unsigned instance, unsigned prim, float u, float v) {
  sp.instance = instance;
  sp.inst = &s.instances[instance];
  sp.material = &s.materials[sp.inst->material];
  sp.back_face = false;
  sp.has_color = false;
  sp.vertex_color = glm::vec4(1.0f);
  const scene::Mesh& mesh = *sp.inst->mesh;
  triangle_point(sp.tri, *sp.inst->info, prim, u, v);
  const TrianglePoint& t = sp.tri;

  glm::vec3 p = t.lerp(mesh.positions);
  sp.position = glm::vec3(sp.inst->to_world * glm::vec4(p, 1.0f));
  // Not yet unit: surface_point_end normalises both.
  sp.geo_normal = sp.inst->winding * (sp.inst->normal_to_world * t.mesh_normal);
  if (sp.inst->info->normals) sp.normal = sp.inst->normal_to_world * t.lerp(mesh.normals);
  if (sp.inst->info->colors) {
    sp.has_color = true;
    sp.vertex_color = t.lerp(mesh.colors);
  }
}

LX_AVX2_CLONE
void surface_point_end(SurfacePoint& sp, const glm::vec3& ray_dir, float cone_width_at_hit) {
  glm::vec3 ng = sp.geo_normal;
  float len2 = glm::dot(ng, ng);
  sp.geo_normal = len2 > 0.0f ? ng * (1.0f / std::sqrt(len2)) : -ray_dir;
  glm::vec3 n = sp.normal;
  sp.normal = sp.geo_normal;
  if (sp.inst->info->normals) {
    float l2 = glm::dot(n, n);
    if (l2 > 0.0f && std::isfinite(l2)) sp.normal = n * (1.0f / std::sqrt(l2));
  }
  float cos_i = glm::dot(sp.geo_normal, ray_dir);
  if (cos_i > 0.0f) {
    sp.back_face = true;
    sp.geo_normal = -sp.geo_normal;
    // Vertex normals are kept on the back of a two-sided surface: the game's
    // fixed-function lighting (and the rasterizer) light both sides with the
    // normal the mesh gives. Without them, the geometric one faces the eye.
    if (!sp.inst->info->normals) sp.normal = -sp.normal;
  }
  sp.footprint = cone_width_at_hit / std::max(std::abs(cos_i), 1e-3f);
}

void surface_point(SurfacePoint& sp, const TraceScene& s, unsigned instance, unsigned prim, float u, float v,
                   const glm::vec3& ray_dir, float cone_width_at_hit) {
  surface_point_begin(sp, s, instance, prim, u, v);
  surface_point_end(sp, ray_dir, cone_width_at_hit);
}

SurfacePoint surface_point(const TraceScene& s, unsigned instance, unsigned prim, float u, float v,
                           const glm::vec3& ray_dir, float cone_width_at_hit) {
  SurfacePoint sp;
  surface_point(sp, s, instance, prim, u, v, ray_dir, cone_width_at_hit);
  return sp;
}

glm::vec3 offset_origin(const SurfacePoint& sp, const glm::vec3& towards) {
  // Large coordinates (exteriors reach 1e5 units) carry float error in
  // proportion to their size.
  glm::vec3 a = glm::abs(sp.position);
  float eps = 1e-3f + 4e-6f * std::max({a.x, a.y, a.z});
  float side = glm::dot(towards, sp.geo_normal) >= 0.0f ? 1.0f : -1.0f;
  return sp.position + sp.geo_normal * (side * eps);
}

SurfaceLook surface_look(const SurfacePoint& sp) {
  SurfaceLook look;
  surface_look(look, sp);
  return look;
}

LX_AVX2_CLONE
void surface_look(SurfaceLook& look, const SurfacePoint& sp) {
  look.glow = glm::vec3(0.0f);
  const MaterialInfo& m = *sp.material;
  look.colors = scene::surface_colors(m.material, sp.has_color ? &sp.vertex_color : nullptr);
  if (!m.textured) {
    look.color = glm::vec4(1.0f, 1.0f, 1.0f, look.colors.alpha);  // what base_color gives without textures
    return;
  }
  const float lod_base = lod_base_of(sp);
  look.color = base_color(m, sp.tri, lod_base, look.colors.alpha);
  using scene::TextureSlot;
  if (bound(m, TextureSlot::Detail)) {
    glm::vec4 detail = sample_bound(m, TextureSlot::Detail, sp.tri, lod_base);
    look.color = glm::vec4(glm::vec3(look.color) * glm::vec3(detail) * 2.0f, look.color.a);
  }
  for (TextureSlot d : {TextureSlot::Decal0, TextureSlot::Decal1, TextureSlot::Decal2, TextureSlot::Decal3})
    if (bound(m, d)) {
      glm::vec4 decal = sample_bound(m, d, sp.tri, lod_base);
      look.color = glm::vec4(glm::mix(glm::vec3(look.color), glm::vec3(decal), decal.a), look.color.a);
    }
  if (bound(m, TextureSlot::Glow)) look.glow = glm::vec3(sample_bound(m, TextureSlot::Glow, sp.tri, lod_base));
}

LX_AVX2_CLONE
void surface_looks(SurfaceLook* look, const SurfacePoint* sp, const bool* active, int count) {
  constexpr int kMax = 16;
  int lane[kMax], n = 0;
  glm::vec2 uv[kMax];
  float lod[kMax];
  const auto base = scene::TextureSlot::Base;
  for (int k = 0; k < std::min(count, kMax); ++k) {
    if (!active[k]) continue;
    const MaterialInfo& m = *sp[k].material;
    if (!m.base_only) {
      surface_look(look[k], sp[k]);
      continue;
    }
    // surface_look's steps for a material with a base texture alone.
    look[k].glow = glm::vec3(0.0f);
    look[k].colors = scene::surface_colors(m.material, sp[k].has_color ? &sp[k].vertex_color : nullptr);
    Lookup q = lookup_of(m, base, sp[k].tri, lod_base_of(sp[k]));
    lane[n] = k;
    uv[n] = q.uv;
    lod[n] = q.lod;
    ++n;
  }
  for (int k = kMax; k < count; ++k)
    if (active[k]) surface_look(look[k], sp[k]);
  // Runs of lanes with one material, each read together.
  bool done[kMax] = {};
  for (int i = 0; i < n; ++i) {
    if (done[i]) continue;
    const MaterialInfo* m = sp[lane[i]].material;
    int idx[kMax], g = 0;
    glm::vec2 guv[kMax];
    float glod[kMax];
    for (int j = i; j < n; ++j)
      if (!done[j] && sp[lane[j]].material == m) {
        done[j] = true;
        idx[g] = lane[j];
        guv[g] = uv[j];
        glod[g] = lod[j];
        ++g;
      }
    glm::vec4 c[kMax];
    sample_texture_lanes(*m->textures[static_cast<size_t>(base)], m->material.slot(base), guv, glod, g, c);
    for (int j = 0; j < g; ++j) {
      look[idx[j]].color = c[j];
      look[idx[j]].color.a *= look[idx[j]].colors.alpha;
    }
  }
}

}  // namespace lx::trace
