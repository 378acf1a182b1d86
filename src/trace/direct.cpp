#include "trace/direct.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "trace/clones.h"
#include "trace/shadow_batch.h"

namespace lx::trace {

namespace {

bool is_zero(const glm::vec3& v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }
float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

float power_heuristic(float a, float b) {
  float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

// AreaMode::Area: whether some point of the light's sphere (radius r) is
// within the light's reach of p and above the horizon of n. Both samplers
// cull with it, so that they sum over the same lights.
bool area_reaches(const TraceOptions& o, const scene::PointLight& l, float r, const glm::vec3& p, const glm::vec3& n) {
  glm::vec3 to_c = l.position - p;
  return glm::length(to_c) - r < scene::influence_radius(o.attenuation, l.radius) && glm::dot(n, to_c) > -r;
}

// One light's share of lit, gathered while its shadow rays are in flight:
// Sum gives acc / divisor, Fraction gives term * (acc.x / divisor).
struct Slot {
  enum Kind { Sum, Fraction } kind = Sum;
  glm::vec3 acc{0.0f};
  glm::vec3 term{0.0f};
  float divisor = 1.0f;

  glm::vec3 value() const { return kind == Sum ? acc / divisor : term * (acc.x / divisor); }
};

// Queues what one light needs; adds a slot unless the light gives nothing here.
void queue_light(const RenderContext& ctx, const DirectQuery& q, int index, const glm::vec3& origin,
                 ShadowBatch& batch, std::vector<Slot>& slots) {
  const TraceOptions& o = ctx.opt;
  const scene::PointLight& l = ctx.scene.source.lights[index];
  const SurfacePoint& sp = q.sp;
  const glm::vec3& p = sp.position;
  const glm::vec3& n = sp.normal;
  const float r = ctx.lights.emitter_radius[index];
  const int N = q.light_samples;

  if (o.shadows == Shadows::Hard) {
    glm::vec3 term = scene::light_term(l, o.attenuation, q.colors, l.position, p, n);
    if (is_zero(term)) return;
    Slot& s = slots.emplace_back();
    s.kind = Slot::Fraction;
    s.term = term;
    glm::vec3 to = l.position - origin;
    float d = glm::length(to);
    // The ray stops at the sphere, so a lamp's own model inside it never
    // shadows the lamp's light; from inside, nothing can.
    if (d <= r) {
      s.acc.x = 1.0f;
      return;
    }
    batch.add(origin, to / d, d - r, &s.acc, glm::vec3(1.0f, 0.0f, 0.0f));
    return;
  }

  if (o.area_mode == AreaMode::SoftShadow) {
    glm::vec3 term = scene::light_term(l, o.attenuation, q.colors, l.position, p, n);
    if (is_zero(term)) return;
    Slot& s = slots.emplace_back();
    s.kind = Slot::Fraction;
    s.term = term;
    s.divisor = static_cast<float>(N);
    SphereView view(p, l.position, r, o.light_sampling);
    PixelSampler::Pair u = q.sampler.pair(dim::light(index, q.bounce));
    for (int j = 0; j < N; ++j) {
      SphereSample x = view.sample(u(q.sample * N + j));
      if (x.weight > 0.0f) batch.add(origin, x.wi, x.distance * (1.0f - 1e-4f), &s.acc, glm::vec3(x.weight, 0.0f, 0.0f));
    }
    return;
  }

  if (!area_reaches(o, l, r, p, n)) return;
  Slot& s = slots.emplace_back();
  s.divisor = static_cast<float>(N);
  SphereView view(p, l.position, r, o.light_sampling);
  PixelSampler::Pair u = q.sampler.pair(dim::light(index, q.bounce));
  for (int j = 0; j < N; ++j) {
    SphereSample x = view.sample(u(q.sample * N + j));
    if (!(x.weight > 0.0f)) continue;
    glm::vec3 term = sample_term(l, o.attenuation, q.colors, x.distance, x.wi, n);
    if (is_zero(term)) continue;
    float w = x.weight;
    if (q.mis && x.pdf > 0.0f) w *= power_heuristic(N * x.pdf, std::max(glm::dot(n, x.wi), 0.0f) / kPi);
    batch.add(origin, x.wi, x.distance * (1.0f - 1e-4f), &s.acc, term * w);
  }
}

// LightPick::One: the query's N shadow rays in all, each to one light of
// the list drawn with probability p_i = w_i / sum(w), where w_i is the
// luminance of the light's unshadowed term at the point. In SoftShadow and
// Hard modes that is the term itself. In Area mode it is a bound-like
// stand-in (the attenuation at the sphere's near side, the cosine floored
// at r/d), which is never 0 while part of the sphere is in reach and above
// the horizon, so that no light that gives something goes undrawn. Each
// ray's light is divided by p_i, so the mean is queue_light's sum over the
// list. A point that every light reaches unshadowed gets that sum with no
// noise in SoftShadow and Hard modes when the lights share one colour.
// Rays leave from the side of the surface facing the light's centre, as
// queue_light's do.
void pick_lights(const RenderContext& ctx, const DirectQuery& q, std::span<const int> lights, ShadowBatch& batch,
                 std::vector<Slot>& slots) {
  const TraceOptions& o = ctx.opt;
  const SurfacePoint& sp = q.sp;
  const glm::vec3& p = sp.position;
  const glm::vec3& n = sp.normal;
  thread_local std::vector<float> cdf;
  thread_local std::vector<glm::vec3> terms;
  cdf.clear();
  terms.clear();
  float total = 0.0f;
  for (int i : lights) {
    const scene::PointLight& l = ctx.scene.source.lights[i];
    const float r = ctx.lights.emitter_radius[i];
    glm::vec3 term(0.0f);
    float w = 0.0f;
    if (o.shadows == Shadows::Hard || o.area_mode == AreaMode::SoftShadow) {
      term = scene::light_term(l, o.attenuation, q.colors, l.position, p, n);
      w = std::abs(luminance(term));
    } else {
      if (area_reaches(o, l, r, p, n)) {
        glm::vec3 to_c = l.position - p;
        float d = glm::length(to_c);
        float att = scene::attenuation(o.attenuation, l.radius, std::max(d - r, 1e-3f));
        float cos_floor = d > r ? std::max(glm::dot(n, to_c) / d, r / d) : 1.0f;
        w = std::abs(luminance(att * cos_floor * l.color * q.colors.diffuse));
      }
    }
    if (!(w > 0.0f) || !std::isfinite(w)) w = 0.0f;
    total += w;
    cdf.push_back(total);
    terms.push_back(term);
  }
  if (!(total > 0.0f)) return;
  const int N = q.light_samples;
  Slot& s = slots.emplace_back();
  s.divisor = static_cast<float>(N);
  PixelSampler::Pair u_pick = q.sampler.pair(dim::light_pick(q.bounce));
  for (int j = 0; j < N; ++j) {
    const uint32_t index = q.sample * static_cast<uint32_t>(N) + static_cast<uint32_t>(j);
    float x = u_pick(index).x * total;
    size_t k = static_cast<size_t>(std::upper_bound(cdf.begin(), cdf.end(), x) - cdf.begin());
    if (k >= cdf.size()) k = cdf.size() - 1;
    while (k > 0 && cdf[k] == cdf[k - 1]) --k;  // never a light of weight 0
    const float pk = (cdf[k] - (k > 0 ? cdf[k - 1] : 0.0f)) / total;
    if (!(pk > 0.0f)) continue;
    const int i = lights[k];
    const scene::PointLight& l = ctx.scene.source.lights[i];
    const float r = ctx.lights.emitter_radius[i];
    const glm::vec3 origin = offset_origin(sp, l.position - p);
    if (o.shadows == Shadows::Hard) {
      glm::vec3 to = l.position - origin;
      float d = glm::length(to);
      if (d <= r)
        s.acc += terms[k] / pk;
      else
        batch.add(origin, to / d, d - r, &s.acc, terms[k] / pk);
      continue;
    }
    SphereView view(p, l.position, r, o.light_sampling);
    SphereSample y = view.sample(q.sampler.pair(dim::light(static_cast<uint32_t>(i), q.bounce))(index));
    if (!(y.weight > 0.0f)) continue;
    glm::vec3 value = o.area_mode == AreaMode::SoftShadow
                          ? terms[k] * (y.weight / pk)
                          : sample_term(l, o.attenuation, q.colors, y.distance, y.wi, n) * (y.weight / pk);
    if (!is_zero(value)) batch.add(origin, y.wi, y.distance * (1.0f - 1e-4f), &s.acc, value);
  }
}

}  // namespace

LX_AVX2_CLONE
glm::vec3 direct_lit(const RenderContext& ctx, const DirectQuery& q, RayCounters& rays) {
  const scene::Environment& env = ctx.scene.source.environment;
  const SurfacePoint& sp = q.sp;
  const auto lights = ctx.lights.lights_at(sp.position, sp.instance, ctx.opt.light_mode);
  if (ctx.opt.shadows == Shadows::None) {
    // Summed in list order (ascending index for LightMode::All), as
    // scene::direct_lighting sums, so that the image matches it exactly.
    glm::vec3 lit = scene::base_lighting(env, q.colors, sp.normal, ctx.sun_direction);
    return ctx.lights.table.sum(lit, lights, sp.position, sp.normal, q.colors.diffuse);
  }

  // Slots live here until the batch is flushed; reserved up front so that
  // the pointers the batch holds stay valid. Not reentrant: nothing below
  // calls direct_lit.
  thread_local std::vector<Slot> slots;
  slots.clear();
  slots.reserve(lights.size() + 1);
  ShadowBatch batch(ctx.scene, sp.footprint);

  glm::vec3 lit;
  if (ctx.opt.sun_shadows && !is_zero(env.sun_color)) {
    scene::Environment no_sun = env;
    no_sun.sun_color = glm::vec3(0.0f);
    lit = scene::base_lighting(no_sun, q.colors, sp.normal, ctx.sun_direction);
    glm::vec3 ls = glm::normalize(env.sun_direction);
    glm::vec3 sun = q.colors.diffuse * env.sun_color * std::max(glm::dot(sp.normal, ls), 0.0f);
    if (!is_zero(sun)) {
      Slot& s = slots.emplace_back();
      s.kind = Slot::Fraction;
      s.term = sun;
      batch.add(offset_origin(sp, ls), ls, std::numeric_limits<float>::infinity(), &s.acc, glm::vec3(1.0f, 0.0f, 0.0f));
    }
  } else {
    lit = scene::base_lighting(env, q.colors, sp.normal, ctx.sun_direction);
  }
  if (ctx.opt.light_pick == LightPick::One && !q.mis)
    pick_lights(ctx, q, lights, batch, slots);
  else
    for (int i : lights)
      queue_light(ctx, q, i, offset_origin(sp, ctx.scene.source.lights[i].position - sp.position), batch, slots);
  batch.flush();
  rays.shadow += batch.cast();
  for (const Slot& s : slots) lit += s.value();
  return lit;
}

glm::vec3 lights_met(const RenderContext& ctx, const SurfacePoint& sp, const scene::SurfaceColors& colors,
                     const glm::vec3& origin, const glm::vec3& wi, float pdf_bsdf, float t_limit) {
  const TraceOptions& o = ctx.opt;
  glm::vec3 sum(0.0f);
  if (!(pdf_bsdf > 0.0f)) return sum;
  for (int i : ctx.lights.lights_at(sp.position, sp.instance, o.light_mode)) {
    const scene::PointLight& l = ctx.scene.source.lights[i];
    float r = ctx.lights.emitter_radius[i];
    float t = intersect_sphere(origin, wi, l.position, r, 0.0f, t_limit);
    if (t <= 0.0f) continue;
    glm::vec3 y = origin + t * wi;
    glm::vec3 term = scene::light_term(l, o.attenuation, colors, y, sp.position, sp.normal);
    if (is_zero(term)) continue;
    SphereView view(sp.position, l.position, r, o.light_sampling);
    if (view.point_light() || !(view.solid_angle() > 0.0f)) continue;
    // One light sample per light at bounce vertices: N = 1.
    float w = power_heuristic(pdf_bsdf, view.pdf(wi));
    sum += term * (w / (view.solid_angle() * pdf_bsdf));
  }
  return sum;
}

}  // namespace lx::trace
