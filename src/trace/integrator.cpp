#include "trace/integrator.h"

#include <algorithm>
#include <cmath>

#include "trace/clones.h"
#include "trace/direct.h"
#include "trace/light_sum.h"
#include "trace/packet_lanes.h"
#include "trace/sphere_light.h"
#include "trace/surface.h"

namespace lx::trace {

namespace {

constexpr int kMaxLayers = 16;
// Bounce rays spread wide: their texture lookups may be blurry.
constexpr float kBounceSpread = 0.05f;

bool any_positive(const glm::vec3& v) { return v.x > 0.0f || v.y > 0.0f || v.z > 0.0f; }

// Diffuse interreflection added to lit at `x0` (see trace.h for the units):
// the path's later vertices' radiance, times the throughput.
glm::vec3 bounce_light(const RenderContext& ctx, const SurfacePoint& x0, const scene::SurfaceColors& c0,
                       const PixelSampler& sampler, uint32_t sample, RayCounters& rays) {
  const TraceOptions& o = ctx.opt;
  glm::vec3 total(0.0f);
  glm::vec3 gamma(1.0f);  // lit at the current vertex -> lit at the first hit
  SurfacePoint x = x0;
  scene::SurfaceColors c = c0;
  for (int k = 1; k <= o.bounces; ++k) {
    glm::vec3 beta = gamma * c.diffuse;  // radiance at the next vertex -> lit at the first hit
    if (!any_positive(beta)) break;
    // Bounces leave on the side the ray came from, whichever way the
    // shading normal of a two-sided back face points.
    glm::vec3 nb = glm::dot(x.normal, x.geo_normal) < 0.0f ? -x.normal : x.normal;
    glm::vec3 tx, ty;
    orthonormal_basis(nb, tx, ty);
    glm::vec3 local = cosine_hemisphere(sampler.get2d(dim::bsdf(static_cast<uint32_t>(k)), sample));
    glm::vec3 wi = glm::normalize(local.x * tx + local.y * ty + local.z * nb);
    if (glm::dot(wi, x.geo_normal) <= 0.0f) break;  // below the true surface
    float pdf = local.z / kPi;
    glm::vec3 origin = offset_origin(x, wi);
    ++rays.bounce;
    Hit h = intersect(ctx.scene, RayKind::Bounce, origin, wi, 0.0f, std::numeric_limits<float>::infinity(), 0.0f,
                      kBounceSpread);
    // The first hit's direct light is all light sampling; later vertices
    // share it with the bounce ray by MIS.
    if (k >= 2 && ctx.mis)
      total += gamma * lights_met(ctx, x, c, origin, wi, pdf, h.hit ? h.t : std::numeric_limits<float>::infinity());
    if (!h.hit) break;
    SurfacePoint y = surface_point(ctx.scene, h.instance, h.prim, h.u, h.v, wi, h.t * kBounceSpread);
    SurfaceLook look = surface_look(y);
    // Light samples here share with a bounce ray from here, if one follows.
    DirectQuery q{y, look.colors, sampler, sample, static_cast<uint32_t>(k), 1, ctx.mis && k < o.bounces};
    glm::vec3 lit = direct_lit(ctx, q, rays);
    glm::vec3 base = glm::vec3(look.color);
    total += beta * (look.glow + base * lit);
    gamma = beta * base;
    x = y;
    c = look.colors;
  }
  return total;
}

// The colour of a surface from its lit value, fog applied.
glm::vec3 lit_colour(const RenderContext& ctx, const SurfacePoint& sp, const SurfaceLook& look, const glm::vec3& lit) {
  // Morrowind clamps the lighting sum; --no-clamp keeps it linear, as a
  // physically based renderer does (bench/cycles compares with one).
  glm::vec3 l = ctx.opt.clamp_lighting ? glm::clamp(lit, 0.0f, 1.0f) : glm::max(lit, glm::vec3(0.0f));
  glm::vec3 colour = glm::vec3(look.color) * l + look.glow;
  const scene::Environment& env = ctx.scene.source.environment;
  if (!env.fog || env.fog_end <= env.fog_start) return colour;  // fog_factor 1: no distance needed
  float f = scene::fog_factor(env, glm::distance(sp.position, ctx.camera_position));
  return glm::mix(env.fog_color, colour, f);
}

// The shaded colour of one surface met by the camera ray, fog applied.
glm::vec3 shade(const RenderContext& ctx, const SurfacePoint& sp, const SurfaceLook& look, const PixelSampler& sampler,
                uint32_t sample, RayCounters& rays) {
  DirectQuery q{sp, look.colors, sampler, sample, 0, ctx.opt.light_samples, false};
  glm::vec3 lit = direct_lit(ctx, q, rays);
  if (ctx.opt.bounces > 0 && any_positive(look.colors.diffuse))
    lit += bounce_light(ctx, sp, look.colors, sampler, sample, rays);
  return lit_colour(ctx, sp, look, lit);
}

// Unshadowed, unbounced light at the lanes `lanes` names, which share one
// light list: four or eight at a time through LightTable::sum_lanes. The same value for
// each as direct_lit gives.
void unshadowed_lit(const RenderContext& ctx, const SurfacePoint* sp, const SurfaceLook* look, const int* lanes,
                    int n, std::span<const int> list, glm::vec3* lit) {
  const scene::Environment& env = ctx.scene.source.environment;
  for (int j = 0; j < n; ++j) {
    int k = lanes[j];
    lit[k] = scene::base_lighting(env, look[k].colors, sp[k].normal, ctx.sun_direction);
  }
  const int width = n > 4 ? LightTable::lane_width() : 4;
  for (int b = 0; b < n; b += width) {
    LightTable::Lanes q;
    glm::vec3 spare[LightTable::kMaxLanes];
    for (int j = 0; j < width; ++j) {
      int k = lanes[std::min(b + j, n - 1)];  // a short group repeats its last lane, into a spare
      q.p[j] = &sp[k].position;
      q.n[j] = &sp[k].normal;
      q.diffuse[j] = &look[k].colors.diffuse;
      spare[j] = lit[k];
      q.lit[j] = b + j < n ? &lit[k] : &spare[j];
    }
    ctx.lights.table.sum_lanes(q, list, width);
  }
}

}  // namespace

glm::vec3 blend_factor(scene::BlendFactor f, const glm::vec4& src, const glm::vec3& dst) {
  using scene::BlendFactor;
  switch (f) {
    case BlendFactor::One: return glm::vec3(1.0f);
    case BlendFactor::Zero: return glm::vec3(0.0f);
    case BlendFactor::SrcColor: return glm::vec3(src);
    case BlendFactor::InvSrcColor: return 1.0f - glm::vec3(src);
    case BlendFactor::DstColor: return dst;
    case BlendFactor::InvDstColor: return 1.0f - dst;
    case BlendFactor::SrcAlpha: return glm::vec3(src.a);
    case BlendFactor::InvSrcAlpha: return glm::vec3(1.0f - src.a);
    case BlendFactor::DstAlpha: return glm::vec3(1.0f);
    case BlendFactor::InvDstAlpha: return glm::vec3(0.0f);
    case BlendFactor::SrcAlphaSaturate: return glm::vec3(0.0f);  // min(src.a, 1 - dst.a) with dst.a = 1
  }
  return glm::vec3(1.0f);
}

glm::vec3 trace_camera_sample(const RenderContext& ctx, const Tracer::Ray& ray, const PixelSampler& sampler,
                              uint32_t sample, RayCounters& rays) {
  ++rays.primary;
  Hit first = intersect(ctx.scene, RayKind::Primary, ray.origin, ray.dir, ray.tnear, ray.tfar, ctx.cone_width,
                        ctx.cone_spread);
  return resolve_camera_sample(ctx, ray, first, sampler, sample, rays);
}

glm::vec3 resolve_camera_sample(const RenderContext& ctx, const Tracer::Ray& ray, const Hit& first,
                                const PixelSampler& sampler, uint32_t sample, RayCounters& rays) {
  struct Layer {
    glm::vec4 src;
    scene::BlendFactor sf, df;
  };
  Layer layers[kMaxLayers];
  int nlayers = 0;
  glm::vec3 behind = ctx.background;
  Hit h = first;
  for (int step = 0; step < kMaxLayers; ++step) {
    if (step > 0) {
      // Whatever comes next lies beyond the last hit.
      ++rays.primary;
      h = intersect(ctx.scene, RayKind::Primary, ray.origin, ray.dir, std::nextafter(h.t, std::numeric_limits<float>::infinity()),
                    ray.tfar, ctx.cone_width, ctx.cone_spread);
    }
    if (!h.hit) break;
    SurfacePoint sp = surface_point(ctx.scene, h.instance, h.prim, h.u, h.v, ray.dir,
                                    ctx.cone_width + h.t * ctx.cone_spread);
    const scene::Material& m = sp.material->material;
    if (sp.back_face && !m.two_sided) continue;  // culled, as the rasterizer culls
    SurfaceLook look = surface_look(sp);
    glm::vec3 c = shade(ctx, sp, look, sampler, sample, rays);
    // Coplanar layers over this surface, in scene order, as the rasterizer
    // blends them over it (clamped writes).
    for (unsigned o : ctx.scene.instances[h.instance].overlays) {
      SurfacePoint so = surface_point(ctx.scene, o, h.prim, h.u, h.v, ray.dir, ctx.cone_width + h.t * ctx.cone_spread);
      SurfaceLook lo = surface_look(so);
      if (lo.color.a <= 0.0f) continue;
      const scene::Material& om = so.material->material;
      glm::vec4 src = glm::clamp(glm::vec4(shade(ctx, so, lo, sampler, sample, rays), lo.color.a), 0.0f, 1.0f);
      glm::vec3 dst = glm::clamp(c, 0.0f, 1.0f);
      c = glm::clamp(glm::vec3(src) * blend_factor(om.src_blend, src, dst) + dst * blend_factor(om.dst_blend, src, dst),
                     0.0f, 1.0f);
    }
    if (sp.material->blend && nlayers < kMaxLayers) {
      layers[nlayers++] = {glm::vec4(c, look.color.a), m.src_blend, m.dst_blend};
      continue;
    }
    behind = c;
    break;
  }
  if (nlayers == 0) return behind;
  // Back to front, in a framebuffer that clamps every write, as GL's does.
  glm::vec3 dst = glm::clamp(behind, 0.0f, 1.0f);
  for (int i = nlayers - 1; i >= 0; --i) {
    glm::vec4 src = glm::clamp(layers[i].src, 0.0f, 1.0f);
    dst = glm::clamp(glm::vec3(src) * blend_factor(layers[i].sf, src, dst) + dst * blend_factor(layers[i].df, src, dst),
                     0.0f, 1.0f);
  }
  return dst;
}

namespace {

constexpr int kLanes = 16;

// resolve_camera_packet for at most kLanes lanes.
LX_AVX2_CLONE
void resolve_lanes(const RenderContext& ctx, const Tracer::Ray* rays, const Hit* first, int count,
                   const PixelSampler* samplers, uint32_t sample, glm::vec3* out, RayCounters& counters) {
  // Left uninitialised (surface.h): surface_point and surface_look write
  // every field of the lanes they fill, and only those lanes are read.
  SurfacePoint sp[kLanes];
  SurfaceLook look[kLanes];
  bool simple[kLanes];
  const TraceScene& ts = ctx.scene;
  for (int k = 0; k < count; ++k) {
    const Hit& h = first[k];
    simple[k] = h.hit && ts.instances[h.instance].overlays.empty() && !material_of(ts, h.instance).blend;
  }
  const bool unshadowed = ctx.opt.shadows == Shadows::None && ctx.opt.bounces == 0;
  // Lanes shaded eight at a time, to the end (packet_lanes.h), leave the
  // rest of this function.
  bool done[kLanes] = {};
  if (unshadowed) {
    shade_unshadowed_lanes(ctx, rays, first, count, simple, done, out);
    int left = 0;
    for (int k = 0; k < count; ++k) {
      if (done[k]) simple[k] = false;
      left += !done[k];
    }
    if (left == 0) return;  // the usual packet
  }
  for (int k = 0; k < count; ++k)
    if (simple[k]) surface_point_begin(sp[k], ts, first[k].instance, first[k].prim, first[k].u, first[k].v);
  for (int k = 0; k < count; ++k)
    if (simple[k]) {
      surface_point_end(sp[k], rays[k].dir, ctx.cone_width + first[k].t * ctx.cone_spread);
      // A culled back face lets the ray go on: the general path takes it.
      if (sp[k].back_face && !sp[k].material->material.two_sided) simple[k] = false;
    }
  // GCC cannot see that the lanes surface_looks reads are the ones
  // surface_point_begin wrote above.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
  surface_looks(look, sp, simple, count);
#pragma GCC diagnostic pop
  if (unshadowed) {
    // Lanes with the same light list (one grid cell, or one object's
    // choice) are lit together.
    // The lists as pointer and size: an array of spans would be zeroed at
    // every call.
    const int* list_data[kLanes];
    size_t list_size[kLanes];
    bool lit_done[kLanes] = {};
    glm::vec3 lit[kLanes];
    for (int k = 0; k < count; ++k)
      if (simple[k]) {
        std::span<const int> l = ctx.lights.lights_at(sp[k].position, sp[k].instance, ctx.opt.light_mode);
        list_data[k] = l.data();
        list_size[k] = l.size();
      }
    for (int k = 0; k < count; ++k) {
      if (!simple[k] || lit_done[k]) continue;
      int lanes[kLanes], n = 0;
      for (int j = k; j < count; ++j)
        if (simple[j] && !lit_done[j] && list_data[j] == list_data[k] && list_size[j] == list_size[k]) {
          lanes[n++] = j;
          lit_done[j] = true;
        }
      unshadowed_lit(ctx, sp, look, lanes, n, std::span<const int>(list_data[k], list_size[k]), lit);
    }
    for (int k = 0; k < count; ++k)
      if (!done[k])
        out[k] += simple[k] ? lit_colour(ctx, sp[k], look[k], lit[k])
                            : resolve_camera_sample(ctx, rays[k], first[k], samplers[k], sample, counters);
    return;
  }
  for (int k = 0; k < count; ++k)
    out[k] += simple[k] ? shade(ctx, sp[k], look[k], samplers[k], sample, counters)
                        : resolve_camera_sample(ctx, rays[k], first[k], samplers[k], sample, counters);
}

}  // namespace

void resolve_camera_packet(const RenderContext& ctx, const Tracer::Ray* rays, const Hit* first, int count,
                           const PixelSampler* samplers, uint32_t sample, glm::vec3* out, RayCounters& counters) {
  for (int b = 0; b < count; b += kLanes)
    resolve_lanes(ctx, rays + b, first + b, std::min(kLanes, count - b), samplers + b, sample, out + b, counters);
}

}  // namespace lx::trace
