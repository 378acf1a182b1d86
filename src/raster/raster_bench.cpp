// Frame time of the generated hall (150 instances, 1280x720) on whatever GL
// the headless context finds: llvmpipe on the CI machines, so these are CPU
// figures, not GPU ones. Every frame ends with glFinish. "Time" is wall
// clock; "CPU" is the whole process (llvmpipe's threads included), which is
// the steadier figure on a shared machine. The 8-light frame of the same
// series is the baseline: with radius culling, 256 lights of realistic
// radius spread over the hall should cost at most twice as much.
//
// Anisotropic filtering is off except in BM_RasterHallAniso8: llvmpipe
// filters anisotropically in software, which costs several times the
// lighting and would hide what these measure.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "raster/context.h"
#include "raster/demo_scene.h"
#include "raster/renderer.h"

namespace {

using namespace lx;

struct Hall {
  scene::Scene scene;
  std::unique_ptr<raster::Renderer> renderer;
};

raster::Context& bench_context() {
#if defined(__GLIBC__)
  // llvmpipe builds each frame's bins and constants in 64 KiB blocks at the
  // top of the heap and frees them when the frame is done; glibc then trims
  // the heap and the next frame faults every page in again. Which frames
  // pay depends on the heap's layout (a renderer's first frame buffer, say),
  // so without the pad the same frame costs 17 or 45 ms CPU by chance.
  mallopt(M_TOP_PAD, 64 << 20);
#endif
  static std::unique_ptr<raster::Context> ctx = raster::Context::headless();
  return *ctx;
}

Hall& hall(int lights) {
  static std::map<int, std::unique_ptr<Hall>> halls;
  auto& h = halls[lights];
  if (!h) {
    h = std::make_unique<Hall>();
    raster::DemoHallOptions o;
    o.lights = lights;
    h->scene = raster::demo_hall(o);
    h->renderer = std::make_unique<raster::Renderer>(bench_context(), h->scene, raster::demo_decoder());
  }
  return *h;
}

raster::RasterOptions hall_options() {
  raster::RasterOptions o;
  o.width = 1280;
  o.height = 720;
  o.anisotropy = 1.0f;
  return o;
}

void run(benchmark::State& state, const raster::RasterOptions& o) {
  Hall& h = hall(int(state.range(0)));
  // Programs built and llvmpipe's state variants compiled outside the timing.
  for (int i = 0; i < 3; ++i) h.renderer->draw(h.scene.camera, o);
  for (auto _ : state) h.renderer->draw(h.scene.camera, o);
  const raster::RenderStats& s = h.renderer->stats();
  state.counters["draws"] = double(s.draw_calls);
  state.counters["passes"] = s.draw_calls ? double(s.light_loop_passes) / double(s.draw_calls) : 0.0;
  state.counters["grid"] = double(s.grid_draws);
  state.SetLabel(bench_context().caps().renderer);
}

// Every light, culled per object and per grid cell (the default).
void BM_RasterHall(benchmark::State& state) { run(state, hall_options()); }
// Every light, culled per object only.
void BM_RasterHallNoGrid(benchmark::State& state) {
  raster::RasterOptions o = hall_options();
  o.light_grid = false;
  run(state, o);
}
// Every fragment loops over every light (its radius test skips the far ones).
void BM_RasterHallUnculled(benchmark::State& state) {
  raster::RasterOptions o = hall_options();
  o.cull_lights_per_object = false;
  run(state, o);
}
// OpenMW's per-object choice, 8 lights an object.
void BM_RasterHallPerObject8(benchmark::State& state) {
  raster::RasterOptions o = hall_options();
  o.light_mode = scene::LightMode::PerObject;
  o.max_lights = 8;
  run(state, o);
}
// OpenMW's attenuation: a shorter reach (1.75 R instead of 3 R).
void BM_RasterHallOpenMWAttenuation(benchmark::State& state) {
  raster::RasterOptions o = hall_options();
  o.attenuation = scene::Attenuation::OpenMW;
  run(state, o);
}
// The default options, 8x anisotropic filtering included.
void BM_RasterHallAniso8(benchmark::State& state) {
  raster::RasterOptions o = hall_options();
  o.anisotropy = raster::RasterOptions().anisotropy;
  run(state, o);
}

#define LX_HALL_ARGS Arg(8)->Arg(17)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()

}  // namespace

BENCHMARK(BM_RasterHall)->LX_HALL_ARGS;
BENCHMARK(BM_RasterHallNoGrid)->LX_HALL_ARGS;
BENCHMARK(BM_RasterHallUnculled)->LX_HALL_ARGS;
BENCHMARK(BM_RasterHallPerObject8)->LX_HALL_ARGS;
BENCHMARK(BM_RasterHallOpenMWAttenuation)->LX_HALL_ARGS;
BENCHMARK(BM_RasterHallAniso8)->Arg(8)->Arg(256)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
