// Tracer throughput against raw Embree on the same rays, in the same run
// (trace/embree_baseline.h): each iteration renders with the tracer and then
// casts the same camera rays, and for the shadow case the same cone-sampled
// shadow rays, with bare rtcIntersect1 / rtcOccluded1. Counters: Mrays/s of
// both and their ratio (the target is at least 0.75). The sample hall has
// the same comparison in bench/render_sample_bench.cpp.
//
// The penumbra benchmarks time a render to a fixed error (RMSE 2% of the
// lit value against a 4096-sample reference): cone sampling with Sobol
// needs far fewer light samples than uniform-area sampling with random
// numbers.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "trace/embree_baseline.h"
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

void trace_vs_embree(benchmark::State& state, Bench& b, bool shadows) {
  TraceOptions o = options(shadows, static_cast<int>(state.range(0)));
  static std::map<const Bench*, baseline::RaySet> sets;
  auto it = sets.find(&b);
  if (it == sets.end()) it = sets.emplace(&b, baseline::make_rays(*b.tracer, b.scene, b.scene.camera, kW, kH, kShadowSamples)).first;
  baseline::compare(state, *b.tracer, b.scene.camera, o, it->second);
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
