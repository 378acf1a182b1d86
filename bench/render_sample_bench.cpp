// Both renderers on the real sample hall (lxsample.esm + patch + BSA, 17
// lights, 209 instances), through the same path `lx render` takes: VFS,
// merged world, cell build, DDS textures streamed from the archive. 1280x720
// for the rasterizer, 320x180 for the tracer. llvmpipe on the CPU cores
// here, so rasterizer figures are CPU figures too.
#include <benchmark/benchmark.h>

#include <stdlib.h>

#include <filesystem>
#include <memory>

#include "raster/context.h"
#include "raster/renderer.h"
#include "sample/sample.h"
#include "scene/camera.h"
#include "tes3/cell_builder.h"
#include "tes3/textures.h"
#include "trace/embree_baseline.h"
#include "trace/trace.h"
#include "vfs/vfs.h"

namespace {

using namespace lx;

struct Hall {
  std::filesystem::path dir;
  std::unique_ptr<vfs::Vfs> vfs;
  scene::Scene scene;
  scene::Camera camera;
};

const Hall& hall() {
  static Hall& h = *[] {
    auto* h = new Hall;
    std::string t = (std::filesystem::temp_directory_path() / "lxbench-XXXXXX").string();
    h->dir = ::mkdtemp(t.data()) ? std::filesystem::path(t) : std::filesystem::temp_directory_path() / "lxbench-hall";
    sample::write_sample(h->dir);
    h->vfs = std::make_unique<vfs::Vfs>(vfs::read_openmw_cfg(h->dir / std::string(sample::kConfigName)));
    tes3::World world = tes3::World::load(*h->vfs);
    tes3::ModelLibrary lib(*h->vfs);
    tes3::BuildReport report;
    h->scene = tes3::build_cell(world, *h->vfs, lib, tes3::CellSpec::parse(sample::kHallName), {}, report);
    h->camera = scene::frame_camera(h->scene, scene::View::Auto, 16.0f / 9.0f);
    return h;
  }();
  return h;
}

void raster_frame(benchmark::State& state, scene::LightMode mode, float anisotropy) {
  const Hall& h = hall();
  static std::unique_ptr<raster::Context> ctx = raster::Context::headless();
  raster::Renderer r(*ctx, h.scene, tes3::texture_decoder());
  raster::RasterOptions o;
  o.width = 1280;
  o.height = 720;
  o.light_mode = mode;
  o.anisotropy = anisotropy;
  r.draw(h.camera, o);  // programs and textures, before the clock
  for (auto _ : state) r.draw(h.camera, o);
  state.counters["draws"] = double(r.stats().draw_calls);
  state.counters["lights"] = double(h.scene.lights.size());
}

void BM_SampleHallRasterAll(benchmark::State& s) { raster_frame(s, scene::LightMode::All, 1.0f); }
void BM_SampleHallRasterPerObject8(benchmark::State& s) { raster_frame(s, scene::LightMode::PerObject, 1.0f); }
void BM_SampleHallRasterAllAniso8(benchmark::State& s) { raster_frame(s, scene::LightMode::All, 8.0f); }

// One sample per pixel, no shadows or soft shadows with 8 samples per light.
trace::TraceOptions hall_trace_options(int width, int height, bool soft) {
  trace::TraceOptions o;
  o.width = width;
  o.height = height;
  o.spp = 1;
  o.light_samples = 8;
  o.shadows = soft ? trace::Shadows::Soft : trace::Shadows::None;
  return o;
}

void BM_SampleHallTrace(benchmark::State& state) {
  const Hall& h = hall();
  trace::Tracer t(h.scene, tes3::texture_decoder());
  trace::TraceOptions o = hall_trace_options(320, 180, state.range(0) != 0);
  uint64_t rays = 0;
  for (auto _ : state) rays += t.render(h.camera, o).stats.rays();
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}

// The tracer against bare Embree on the same rays (trace/embree_baseline.h),
// 256x144 as on the generated scenes. Args: shadows (0 none, 1 soft with 8
// samples per light), threads (1, and 0 = all).
void BM_SampleHallTraceVsEmbree(benchmark::State& state) {
  const Hall& h = hall();
  static trace::Tracer t(h.scene, tes3::texture_decoder());
  trace::TraceOptions o = hall_trace_options(256, 144, state.range(0) != 0);
  o.threads = static_cast<int>(state.range(1));
  static const trace::baseline::RaySet primary = trace::baseline::make_rays(t, h.scene, h.camera, o.width, o.height, 0);
  static const trace::baseline::RaySet shadow =
      trace::baseline::make_rays(t, h.scene, h.camera, o.width, o.height, o.light_samples);
  trace::baseline::compare(state, t, h.camera, o, state.range(0) ? shadow : primary);
}

#define LX_FRAME Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()
BENCHMARK(BM_SampleHallRasterAll)->LX_FRAME;
BENCHMARK(BM_SampleHallRasterPerObject8)->LX_FRAME;
BENCHMARK(BM_SampleHallRasterAllAniso8)->LX_FRAME;
BENCHMARK(BM_SampleHallTrace)->Arg(0)->Arg(1)->LX_FRAME;
BENCHMARK(BM_SampleHallTraceVsEmbree)->ArgsProduct({{0, 1}, {1, 0}})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
