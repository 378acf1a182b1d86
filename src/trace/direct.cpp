#include "trace/direct.h"

#include <cmath>
#include <limits>
#include <vector>

#include "trace/shadow_batch.h"

namespace lx::trace {

namespace {

bool is_zero(const glm::vec3& v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

float power_heuristic(float a, float b) {
  float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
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

  // Area: nothing to do when no point of the sphere is within reach or
  // above the horizon.
  glm::vec3 to_c = l.position - p;
  float d = glm::length(to_c);
  if (d - r >= scene::influence_radius(o.attenuation, l.radius)) return;
  if (glm::dot(n, to_c) <= -r) return;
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

}  // namespace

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
