// Tracer throughput against raw Embree on the same rays, in the same run:
// each iteration renders with the tracer (shading, light lists, sampling,
// filters and all) and then casts the same camera rays, and for the shadow
// case the same cone-sampled shadow rays (made beforehand, untimed), with
// bare rtcIntersect1 / rtcOccluded1 on the tracer's own Embree scene. Counters: Mrays/s of both
// and their ratio (the target is at least 0.75).
//
// The penumbra benchmarks time a render to a fixed error (RMSE 2% of the
// lit value against a 4096-sample reference): cone sampling with Sobol
// needs far fewer light samples than uniform-area sampling with random
// numbers.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "scene/lighting.h"
#include "trace/sampler.h"
#include "trace/sphere_light.h"
#include "trace/test_scenes.h"
#include "trace/trace.h"

namespace {

using namespace lx;
using namespace lx::trace;

constexpr int kW = 256, kH = 144, kShadowSamples = 8;

struct Bench {
  scene::Scene scene;
  std::unique_ptr<Tracer> tracer;
};

Bench& room() {
  static Bench b = [] {
    Bench x{testing::room_scene(), nullptr};
    x.tracer = std::make_unique<Tracer>(x.scene, scene::TextureDecoder{});
    return x;
  }();
  return b;
}

Bench& million() {
  static Bench b = [] {
    Bench x{testing::million_scene(), nullptr};
    x.tracer = std::make_unique<Tracer>(x.scene, scene::TextureDecoder{});
    return x;
  }();
  return b;
}

TraceOptions options(bool shadows, int threads) {
  TraceOptions o;
  o.width = kW;
  o.height = kH;
  o.spp = 1;
  o.light_samples = kShadowSamples;
  o.shadows = shadows ? Shadows::Soft : Shadows::None;
  o.threads = threads;
  return o;
}

// The same rays for bare Embree: camera rays through pixel centres and,
// for the shadow case, kShadowSamples cone samples per light in reach, from
// the same per-pixel streams. Made once, before any timing.
struct RaySet {
  std::vector<RTCRayHit> primary;
  std::vector<RTCRay> shadow;
};

RTCRay make_ray(const glm::vec3& o, const glm::vec3& d, float tnear, float tfar) {
  RTCRay r{};
  r.org_x = o.x;
  r.org_y = o.y;
  r.org_z = o.z;
  r.dir_x = d.x;
  r.dir_y = d.y;
  r.dir_z = d.z;
  r.tnear = tnear;
  r.tfar = tfar;
  r.mask = 0xffffffffu;
  return r;
}

RaySet make_rays(const Bench& b) {
  auto* root = static_cast<RTCScene>(b.tracer->embree_scene());
  const scene::Scene& s = b.scene;
  RaySet set;
  RTCIntersectContext ctx;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      Tracer::Ray r = Tracer::camera_ray(s.camera, kW, kH, x + 0.5f, y + 0.5f);
      RTCRayHit rh{};
      rh.ray = make_ray(r.origin, r.dir, r.tnear, r.tfar);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      set.primary.push_back(rh);
      rtcInitIntersectContext(&ctx);
      rtcIntersect1(root, &ctx, &rh);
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
        for (int j = 0; j < kShadowSamples; ++j) {
          SphereSample smp = view.sample(u(static_cast<uint32_t>(j)));
          glm::vec3 d = smp.point - o;
          float len = glm::length(d);
          set.shadow.push_back(make_ray(o, d / len, 0.0f, len * (1 - 1e-4f)));
        }
      }
    }
  return set;
}

// Casts the set (the shadow rays only when asked); returns the rays cast.
uint64_t raw_embree(const Bench& b, const RaySet& set, bool shadows, int threads) {
  auto* root = static_cast<RTCScene>(b.tracer->embree_scene());
  tbb::task_arena arena(threads > 0 ? threads : tbb::this_task_arena::max_concurrency());
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, set.primary.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      for (size_t i = r.begin(); i != r.end(); ++i) {
        RTCRayHit rh = set.primary[i];
        rtcIntersect1(root, &ctx, &rh);
        benchmark::DoNotOptimize(rh.hit.geomID);
      }
    });
    if (!shadows) return;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, set.shadow.size(), 1024), [&](const tbb::blocked_range<size_t>& r) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      for (size_t i = r.begin(); i != r.end(); ++i) {
        RTCRay ray = set.shadow[i];
        rtcOccluded1(root, &ctx, &ray);
        benchmark::DoNotOptimize(ray.tfar);
      }
    });
  });
  return set.primary.size() + (shadows ? set.shadow.size() : 0);
}

void trace_vs_embree(benchmark::State& state, Bench& b, bool shadows) {
  int threads = static_cast<int>(state.range(0));
  TraceOptions o = options(shadows, threads);
  static std::map<const Bench*, RaySet> sets;
  auto it = sets.find(&b);
  if (it == sets.end()) it = sets.emplace(&b, make_rays(b)).first;
  const RaySet& set = it->second;
  double t_trace = 0, t_raw = 0;
  uint64_t r_trace = 0, r_raw = 0;
  for (auto _ : state) {
    TraceResult r = b.tracer->render(b.scene.camera, o);
    t_trace += r.stats.seconds;
    r_trace += r.stats.rays();
    auto start = std::chrono::steady_clock::now();
    r_raw += raw_embree(b, set, shadows, threads);
    t_raw += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  double trace_rate = r_trace / t_trace / 1e6, raw_rate = r_raw / t_raw / 1e6;
  state.counters["trace_Mrays/s"] = trace_rate;
  state.counters["embree_Mrays/s"] = raw_rate;
  state.counters["ratio"] = trace_rate / raw_rate;
  state.counters["rays/frame"] = static_cast<double>(r_trace) / state.iterations();
  state.counters["Mtris"] = b.tracer->triangle_count() / 1e6;
}

void BM_TraceRoomPrimary(benchmark::State& s) { trace_vs_embree(s, room(), false); }
void BM_TraceRoomShadow(benchmark::State& s) { trace_vs_embree(s, room(), true); }
void BM_TraceMillionPrimary(benchmark::State& s) { trace_vs_embree(s, million(), false); }
void BM_TraceMillionShadow(benchmark::State& s) { trace_vs_embree(s, million(), true); }
// Arg: threads (1, and 0 = all).
BENCHMARK(BM_TraceRoomPrimary)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraceRoomShadow)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraceMillionPrimary)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraceMillionShadow)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TraceBuildMillion(benchmark::State& state) {
  scene::Scene s = testing::million_scene();
  for (auto _ : state) {
    Tracer t(s, {});
    benchmark::DoNotOptimize(t.embree_scene());
  }
  state.counters["Mtris"] = s.triangle_count() / 1e6;
}
BENCHMARK(BM_TraceBuildMillion)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// --- Time to a fixed error on the penumbra ---------------------------------

struct Penumbra {
  scene::Scene scene = testing::penumbra_scene(8);
  std::unique_ptr<Tracer> tracer = std::make_unique<Tracer>(scene, scene::TextureDecoder{});
  std::vector<float> reference;
  float lit = 0;
};

TraceOptions penumbra_options(LightSampling m, SampleSequence q, int n) {
  TraceOptions o;
  o.width = 64;
  o.height = 36;
  o.spp = 1;
  o.light_samples = n;
  o.light_sampling = m;
  o.sequence = q;
  o.threads = 1;
  return o;
}

Penumbra& penumbra() {
  static Penumbra p = [] {
    Penumbra x;
    TraceResult r = x.tracer->render(x.scene.camera, penumbra_options(LightSampling::Cone, SampleSequence::Sobol, 4096));
    x.reference = r.color.rgba;
    x.lit = r.color.at(63, 18)[0];
    return x;
  }();
  return p;
}

double rmse(const std::vector<float>& a, const std::vector<float>& b) {
  double e = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.size(); i += 4, ++n) e += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(e / n);
}

void time_to_error(benchmark::State& state, LightSampling m, SampleSequence q) {
  Penumbra& p = penumbra();
  const double target = 0.02 * p.lit;
  // The fewest samples (a power of two) whose error, averaged over seeds,
  // reaches the target.
  int n = 1;
  double err = 0;
  for (; n <= 1 << 16; n *= 2) {
    err = 0;
    for (uint64_t seed = 0; seed < 4; ++seed) {
      TraceOptions o = penumbra_options(m, q, n);
      o.seed = seed + 1;
      err += rmse(p.tracer->render(p.scene.camera, o).color.rgba, p.reference) / 4;
    }
    if (err <= target) break;
  }
  TraceOptions o = penumbra_options(m, q, n);
  for (auto _ : state) benchmark::DoNotOptimize(p.tracer->render(p.scene.camera, o).rgba8.data());
  state.counters["light_samples"] = n;
  state.counters["rmse/lit"] = err / p.lit;
}

void BM_TracePenumbraToErrorConeSobol(benchmark::State& s) { time_to_error(s, LightSampling::Cone, SampleSequence::Sobol); }
void BM_TracePenumbraToErrorConeSobolOwen(benchmark::State& s) {
  time_to_error(s, LightSampling::Cone, SampleSequence::SobolOwen);
}
void BM_TracePenumbraToErrorConeRandom(benchmark::State& s) { time_to_error(s, LightSampling::Cone, SampleSequence::Random); }
void BM_TracePenumbraToErrorAreaRandom(benchmark::State& s) {
  time_to_error(s, LightSampling::UniformArea, SampleSequence::Random);
}
BENCHMARK(BM_TracePenumbraToErrorConeSobol)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TracePenumbraToErrorConeSobolOwen)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TracePenumbraToErrorConeRandom)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TracePenumbraToErrorAreaRandom)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
