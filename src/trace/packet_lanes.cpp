// shade_unshadowed_lanes: what surface_point, surface_look, unshadowed_lit
// and lit_colour (integrator.cpp) do for one lane, done for eight lanes
// that met one instance (a 4 x 4 packet of the sample hall meets 1.5
// instances on average), so that the instance's matrices and material are
// the same in every lane and each step is one vector operation. Each lane
// goes through the same IEEE operations in the same order as the scalar
// functions (vec8.h's helpers follow glm's), so the colours are the same
// floats; CameraPacket.EveryLaneIsTheSingleSampleResult holds them to it.
//
// Written for #13: shading a packet one lane at a time, through structs of
// one lane each, left the sample hall's primary rays at 0.74 of raw
// Embree's speed with Embree's AVX2 kernels (the goal: 0.75); with this
// path, 0.82 (docs/PERFORMANCE.md).
#include "trace/packet_lanes.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "trace/surface.h"
#include "trace/vec8.h"

namespace lx::trace {

namespace {

constexpr int kMaxLanes = 16;
// Fewer lanes of one instance than this are left to the one-lane code: the
// vector steps cost as much for one lane as for eight.
constexpr int kMinVectorLanes = 3;

bool vectorisable(const MaterialInfo& m) { return !m.textured || m.base_only; }

#ifdef LX_VEC8
using namespace vec8;

// Lanes idx[0..g) met instance `instance`, whose material is vectorisable;
// g <= 8. Short runs repeat their last lane in the spare vector lanes,
// which are computed and not used.
LX_VEC8_TARGET void shade8(const RenderContext& ctx, const Tracer::Ray* rays, const Hit* hits, unsigned instance,
                           const int* idx, int g, bool* plain, bool* done, glm::vec3* out) {
  const TraceScene& s = ctx.scene;
  const InstanceInfo& in = s.instances[instance];
  const MeshInfo& info = *in.info;
  const scene::Mesh& mesh = *in.mesh;
  const MaterialInfo& mi = s.materials[static_cast<size_t>(in.material)];
  const scene::Material& mat = mi.material;
  int lane[8];
  for (int j = 0; j < 8; ++j) lane[j] = idx[std::min(j, g - 1)];

  // The hits (prim, u, v, t: a Hit's last four fields) and the rays'
  // directions, a lane a row, transposed.
  static_assert(offsetof(Hit, t) == offsetof(Hit, prim) + 12);
  __m128 r[8];
  for (int j = 0; j < 8; ++j) r[j] = _mm_loadu_ps(reinterpret_cast<const float*>(&hits[lane[j]].prim));
  const V4 hit = transpose(r);
  for (int j = 0; j < 8; ++j) r[j] = _mm_loadu_ps(&rays[lane[j]].dir.x);  // dir, then tnear
  const V3 dir = xyz(transpose(r));
  uint32_t prim[8], i0[8], i1[8], i2[8];
  for (int j = 0; j < 8; ++j) {
    prim[j] = hits[lane[j]].prim;
    const uint32_t* tri = mesh.indices.data() + static_cast<size_t>(prim[j]) * 3;
    i0[j] = tri[0];
    i1[j] = tri[1];
    i2[j] = tri[2];
  }
  const F w[3] = {sub(sub(bc(1.0f), hit.y), hit.z), hit.y, hit.z};  // triangle_point's 1.0f - u - v, u, v

  // surface_point_begin
  const size_t nv = mesh.positions.size();
  auto position_of = [&](uint32_t i) LX_VEC8_TARGET { return load3(mesh.positions.data(), i, nv); };
  const V3 p0 = xyz(gather_rows(i0, position_of)), p1 = xyz(gather_rows(i1, position_of)),
           p2 = xyz(gather_rows(i2, position_of));
  const V3 mesh_normal = cross(sub3(p1, p0), sub3(p2, p0));
  const V3 position = transform_point(in.to_world, lerp3(p0, p1, p2, w));
  V3 geo = scale(times(in.normal_to_world, mesh_normal), bc(in.winding));
  V3 shading{};
  if (info.normals) {
    auto normal_of = [&](uint32_t i) LX_VEC8_TARGET { return load3(mesh.normals.data(), i, nv); };
    shading = times(in.normal_to_world, lerp3(xyz(gather_rows(i0, normal_of)), xyz(gather_rows(i1, normal_of)),
                                              xyz(gather_rows(i2, normal_of)), w));
  }

  // surface_point_end
  const F zero = _mm256_setzero_ps(), one = bc(1.0f);
  const F len2 = dot(geo, geo);
  geo = pick3(_mm256_cmp_ps(len2, zero, _CMP_GT_OQ), scale(geo, _mm256_div_ps(one, _mm256_sqrt_ps(len2))), neg3(dir));
  V3 normal = geo;
  if (info.normals) {
    const F l2 = dot(shading, shading);
    const F ok = _mm256_and_ps(_mm256_cmp_ps(l2, zero, _CMP_GT_OQ), _mm256_cmp_ps(l2, bc(INFINITY), _CMP_LT_OQ));
    normal = pick3(ok, scale(shading, _mm256_div_ps(one, _mm256_sqrt_ps(l2))), geo);
  }
  const F cos_i = dot(geo, dir);
  const F back = _mm256_cmp_ps(cos_i, zero, _CMP_GT_OQ);
  if (!info.normals) normal = pick3(back, neg3(normal), normal);
  const int back_bits = _mm256_movemask_ps(back);
  const F width = add(bc(ctx.cone_width), mul(hit.w, bc(ctx.cone_spread)));
  const F footprint = _mm256_div_ps(width, std_max(_mm256_andnot_ps(bc(-0.0f), cos_i), bc(1e-3f)));

  // surface_look: scene::surface_colors, then the base texture or white.
  V3 ambient = bc3(mat.ambient), diffuse = bc3(mat.diffuse), emissive = bc3(mat.emissive);
  if (info.colors) {
    auto colour_of = [&](uint32_t i) LX_VEC8_TARGET { return load4(mesh.colors.data(), i); };
    const V4 c0 = gather_rows(i0, colour_of), c1 = gather_rows(i1, colour_of), c2 = gather_rows(i2, colour_of);
    const V3 vc{lerp(c0.x, c1.x, c2.x, w), lerp(c0.y, c1.y, c2.y, w), lerp(c0.z, c1.z, c2.z, w)};
    if (mat.vertex_colors == scene::VertexColorMode::Emissive) emissive = vc;
    if (mat.vertex_colors == scene::VertexColorMode::AmbientDiffuse) ambient = diffuse = vc;
  }
  if (!mat.lighting) ambient = diffuse = V3{zero, zero, zero};
  V3 colour{one, one, one};
  if (mi.textured) {
    using scene::TextureSlot;
    const scene::TextureBinding& b = mat.slot(TextureSlot::Base);
    const int set = uv_set_of(info, b.uv_set);
    alignas(32) glm::vec2 uv[8];
    alignas(32) float lod[8] = {};
    if (set >= 0) {
      const glm::vec2* uvs = mesh.uvs[static_cast<size_t>(set)].data();
      auto uv_of = [&](uint32_t i) LX_VEC8_TARGET { return load2(uvs, i); };
      const V4 t0 = gather_rows(i0, uv_of), t1 = gather_rows(i1, uv_of), t2 = gather_rows(i2, uv_of);
      const F u = lerp(t0.x, t1.x, t2.x, w), v = lerp(t0.y, t1.y, t2.y, w);
      const F lo = _mm256_unpacklo_ps(u, v), hi = _mm256_unpackhi_ps(u, v);
      _mm256_store_ps(&uv[0].x, _mm256_permute2f128_ps(lo, hi, 0x20));
      _mm256_store_ps(&uv[4].x, _mm256_permute2f128_ps(lo, hi, 0x31));
      if (b.mipmaps) {
        const float* per_triangle = info.uv_lod[static_cast<size_t>(set)].data();
        alignas(32) float tl[8];
        for (int j = 0; j < 8; ++j) tl[j] = per_triangle[prim[j]];
        const F base = add(lod_log2(footprint), bc(in.lod_scale));  // lod_base_of
        _mm256_store_ps(lod, add(add(base, _mm256_load_ps(tl)),
                                 bc(mi.texel_lod[static_cast<size_t>(TextureSlot::Base)])));  // texture_lod_in
      }
    } else {
      std::fill(uv, uv + 8, glm::vec2(0.0f));
    }
    glm::vec4 c[8];
    sample_texture_lanes(*mi.textures[static_cast<size_t>(TextureSlot::Base)], b, uv, lod, g, c);
    for (int j = 0; j < 8; ++j) r[j] = _mm_loadu_ps(&c[std::min(j, g - 1)].x);
    colour = xyz(transpose(r));
  }

  // unshadowed_lit: scene::base_lighting, then the lights of each lane's list.
  const scene::Environment& env = s.source.environment;
  const F sun = std_max(dot(normal, bc3(ctx.sun_direction)), zero);
  const V3 base =
      add3(add3(emissive, mul3(ambient, bc3(env.ambient))), scale(mul3(diffuse, bc3(env.sun_color)), sun));
  alignas(32) float P[3][8], N[3][8], K[3][8], lit[3][8];
  const F* parts[4][3] = {{&position.x, &position.y, &position.z},
                          {&normal.x, &normal.y, &normal.z},
                          {&diffuse.x, &diffuse.y, &diffuse.z},
                          {&base.x, &base.y, &base.z}};
  float(*arrays[4])[8] = {P, N, K, lit};
  for (int a = 0; a < 4; ++a)
    for (int c = 0; c < 3; ++c) _mm256_store_ps(arrays[a][c], *parts[a][c]);
  // The lists as pointer and size (an array of spans is zeroed first). The
  // modes other than All choose per instance: one list for every lane.
  const int* list_data[8];
  size_t list_size[8];
  const bool per_instance = ctx.opt.light_mode != scene::LightMode::All;
  for (int j = 0; j < g; ++j) {
    if (per_instance && j > 0) {
      list_data[j] = list_data[0];
      list_size[j] = list_size[0];
      continue;
    }
    std::span<const int> l =
        ctx.lights.lights_at(glm::vec3(P[0][j], P[1][j], P[2][j]), instance, ctx.opt.light_mode);
    list_data[j] = l.data();
    list_size[j] = l.size();
  }
  bool summed[8] = {};
  for (int j = 0; j < g; ++j) {
    if (summed[j]) continue;
    bool all = true;
    for (int k = j + 1; k < g; ++k) all = all && list_data[k] == list_data[j] && list_size[k] == list_size[j];
    const std::span<const int> list(list_data[j], list_size[j]);
    if (all && j == 0) {  // the usual case: every lane has one list
      LightTable::Arrays q{P[0], P[1], P[2], N[0], N[1], N[2], K[0], K[1], K[2], lit[0], lit[1], lit[2]};
      ctx.lights.table.sum_arrays(q, list);
      break;
    }
    // Every lane takes this list's sums; the lanes that have the list keep them.
    alignas(32) float sums[3][8];
    std::memcpy(sums, lit, sizeof sums);
    LightTable::Arrays q{P[0], P[1], P[2], N[0], N[1], N[2], K[0], K[1], K[2], sums[0], sums[1], sums[2]};
    ctx.lights.table.sum_arrays(q, list);
    for (int k = j; k < g; ++k)
      if (!summed[k] && list_data[k] == list_data[j] && list_size[k] == list_size[j]) {
        summed[k] = true;
        for (int c = 0; c < 3; ++c) lit[c][k] = sums[c][k];
      }
  }

  // lit_colour: the clamp (or not), the colour, the fog.
  V3 l{_mm256_load_ps(lit[0]), _mm256_load_ps(lit[1]), _mm256_load_ps(lit[2])};
  l = {std_max(l.x, zero), std_max(l.y, zero), std_max(l.z, zero)};
  if (ctx.opt.clamp_lighting) l = {glm_min(l.x, one), glm_min(l.y, one), glm_min(l.z, one)};
  V3 result = add3(mul3(colour, l), V3{zero, zero, zero});  // + glow, which is 0
  if (env.fog && env.fog_end > env.fog_start) {
    const V3 to = sub3(bc3(ctx.camera_position), position);  // glm::distance(p, camera) is length(camera - p)
    const F q = _mm256_div_ps(sub(bc(env.fog_end), _mm256_sqrt_ps(dot(to, to))), bc(env.fog_end - env.fog_start));
    // std::clamp(q, 0, 1): q < 0 ? 0 : (1 < q ? 1 : q)
    const F f = pick(_mm256_cmp_ps(q, zero, _CMP_LT_OQ), zero, _mm256_min_ps(one, q));
    const F keep = sub(one, f);  // glm::mix(fog, colour, f) = fog * (1 - f) + colour * f
    result = add3(scale(bc3(env.fog_color), keep), scale(result, f));
  }
  alignas(32) float o[3][8];
  _mm256_store_ps(o[0], result.x);
  _mm256_store_ps(o[1], result.y);
  _mm256_store_ps(o[2], result.z);
  for (int j = 0; j < g; ++j) {
    const int k = idx[j];
    if ((back_bits >> j & 1) && !mat.two_sided) {
      plain[k] = false;  // culled, as the rasterizer culls: the ray goes on
      continue;
    }
    out[k] += glm::vec3(o[0][j], o[1][j], o[2][j]);
    done[k] = true;
  }
}
#endif

}  // namespace

void shade_unshadowed_lanes(const RenderContext& ctx, const Tracer::Ray* rays, const Hit* hits, int count,
                            bool* plain, bool* done, glm::vec3* out) {
#ifdef LX_VEC8
  if (!vec8::cpu_has_avx2()) return;
  const TraceScene& s = ctx.scene;
  bool seen[kMaxLanes] = {};
  const int n = std::min(count, kMaxLanes);
  for (int i = 0; i < n; ++i) {
    if (!plain[i] || seen[i]) continue;
    const unsigned instance = hits[i].instance;
    int idx[8], g = 0;
    for (int j = i; j < n && g < 8; ++j)
      if (plain[j] && !seen[j] && hits[j].instance == instance) {
        seen[j] = true;
        idx[g++] = j;
      }
    if (g >= kMinVectorLanes && vectorisable(material_of(s, instance)))
      shade8(ctx, rays, hits, instance, idx, g, plain, done, out);
  }
#else
  (void)ctx, (void)rays, (void)hits, (void)count, (void)plain, (void)done, (void)out;
#endif
}

}  // namespace lx::trace
