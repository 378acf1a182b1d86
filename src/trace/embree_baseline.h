// The raw-Embree side of the tracer benchmarks (src/trace/trace_bench.cpp on
// generated scenes, bench/render_sample_bench.cpp on the sample hall): the
// rays one tracer render casts, made once and untimed, then cast again with
// bare rtcIntersect1 / rtcOccluded1 on the tracer's own Embree scene.
// Benchmarks only; nothing in the library includes it. The rays carry the
// tracer's RayContext, so that scenes with alpha-tested or blended materials
// run the same Embree filter functions for both.
#pragma once

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "scene/lighting.h"
#include "trace/sampler.h"
#include "trace/sphere_light.h"
#include "trace/trace.h"
#include "trace/render_context.h"
#include "trace/trace_scene.h"

namespace lx::trace::baseline {

// Camera rays through pixel centres and, when `shadow_samples` > 0, that
// many cone samples towards each light in reach of the first hit, from the
// same per-pixel streams the tracer uses.
struct RaySet {
  std::vector<RTCRayHit> primary;
  std::vector<RTCRay> shadow;
};

inline RaySet make_rays(const Tracer& tracer, const scene::Scene& s, const scene::Camera& camera, int W, int H,
                        int shadow_samples) {
  auto* root = static_cast<RTCScene>(tracer.embree_scene());
  const auto* ts = static_cast<const TraceScene*>(tracer.filter_scene());
  RaySet set;
  set.primary.reserve(static_cast<size_t>(W) * H);
  RayContext ctx;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      Tracer::Ray r = Tracer::camera_ray(camera, W, H, x + 0.5f, y + 0.5f);
      RTCRayHit rh{};
      rh.ray = make_rtc_ray(r.origin, r.dir, r.tnear, r.tfar);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      set.primary.push_back(rh);
      if (shadow_samples <= 0) continue;
      init_context(ctx, ts, RayKind::Primary, 0.0f, 0.0f);
      rtcIntersect1(root, &ctx.embree, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      glm::vec3 p = r.origin + rh.ray.tfar * r.dir;
      glm::vec3 n = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
      if (glm::dot(n, r.dir) > 0) n = -n;
      glm::vec3 o = p + n * 0.01f;
      PixelSampler sampler(0, static_cast<uint32_t>(x), static_cast<uint32_t>(y), SampleSequence::Sobol);
      for (size_t i = 0; i < s.lights.size(); ++i) {
        const scene::PointLight& l = s.lights[i];
        glm::vec3 to = l.position - p;
        if (glm::length(to) - l.emitter_radius >= scene::influence_radius(scene::Attenuation::Vanilla, l.radius)) continue;
        if (glm::dot(n, to) <= -l.emitter_radius) continue;
        SphereView view(p, l.position, l.emitter_radius, LightSampling::Cone);
        auto u = sampler.pair(dim::light(static_cast<uint32_t>(i), 0));
        for (int j = 0; j < shadow_samples; ++j) {
          SphereSample smp = view.sample(u(static_cast<uint32_t>(j)));
          glm::vec3 d = smp.point - o;
          float len = glm::length(d);
          set.shadow.push_back(make_rtc_ray(o, d / len, 0.0f, len * (1 - 1e-4f)));
        }
      }
    }
  return set;
}

// Casts the set (the shadow rays only when asked); returns the rays cast.
// Scenes with alpha-tested or blended materials have Embree filter
// functions, which read the tracer's RayContext: the bare rays carry one
// too, so Embree runs the same filters on them (plain rtcInitIntersectContext
// otherwise).
inline uint64_t cast(const Tracer& tracer, const RaySet& set, bool shadows, int threads) {
  auto* root = static_cast<RTCScene>(tracer.embree_scene());
  const auto* ts = static_cast<const TraceScene*>(tracer.filter_scene());
  tbb::task_arena arena(threads > 0 ? threads : tbb::this_task_arena::max_concurrency());
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, set.primary.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
      RayContext ctx;
      init_context(ctx, ts, RayKind::Primary, 0.0f, 0.0f);
      for (size_t i = r.begin(); i != r.end(); ++i) {
        RTCRayHit rh = set.primary[i];
        rtcIntersect1(root, &ctx.embree, &rh);
        benchmark::DoNotOptimize(rh.hit.geomID);
      }
    });
    if (!shadows) return;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, set.shadow.size(), 1024), [&](const tbb::blocked_range<size_t>& r) {
      RayContext ctx;
      init_context(ctx, ts, RayKind::Shadow, 0.0f, 0.0f);
      for (size_t i = r.begin(); i != r.end(); ++i) {
        RTCRay ray = set.shadow[i];
        rtcOccluded1(root, &ctx.embree, &ray);
        benchmark::DoNotOptimize(ray.tfar);
      }
    });
  });
  return set.primary.size() + (shadows ? set.shadow.size() : 0);
}

// Each iteration renders with the tracer (shading, light lists, sampling,
// filters and all) and then casts `set` bare. Counters: Mrays/s of both and
// their ratio.
inline void compare(benchmark::State& state, Tracer& tracer, const scene::Camera& camera, const TraceOptions& o,
                    const RaySet& set) {
  const bool shadows = o.shadows != Shadows::None;
  double t_trace = 0, t_raw = 0;
  uint64_t r_trace = 0, r_raw = 0;
  for (auto _ : state) {
    TraceResult r = tracer.render(camera, o);
    t_trace += r.stats.seconds;
    r_trace += r.stats.rays();
    auto start = std::chrono::steady_clock::now();
    r_raw += cast(tracer, set, shadows, o.threads);
    t_raw += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  double trace_rate = r_trace / t_trace / 1e6, raw_rate = r_raw / t_raw / 1e6;
  state.counters["trace_Mrays/s"] = trace_rate;
  state.counters["embree_Mrays/s"] = raw_rate;
  state.counters["ratio"] = trace_rate / raw_rate;
  state.counters["rays/frame"] = static_cast<double>(r_trace) / state.iterations();
  state.counters["Mtris"] = tracer.triangle_count() / 1e6;
}

}  // namespace lx::trace::baseline
