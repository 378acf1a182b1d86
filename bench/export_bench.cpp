// lx export's cost against the cost it is measured by: building the same
// cell and rendering it once with the rasterizer, as `lx render` does (a
// new headless context, textures uploaded, shader programs built, one
// 1280x720 frame read back). Both start from a loaded world and build the
// cell with a new model library (every model parsed). Counters: MB written,
// textures encoded. The sample hall (209 instances, 17 lights) and the
// sample coast at --radius 1 (3x3 cells with terrain).
#include <benchmark/benchmark.h>

#include <stdlib.h>

#include <filesystem>
#include <memory>

#include "formats/image/raster_writer.h"
#include "gltf/export.h"
#include "raster/context.h"
#include "raster/renderer.h"
#include "sample/sample.h"
#include "scene/camera.h"
#include "tes3/cell_builder.h"
#include "tes3/textures.h"
#include "vfs/vfs.h"

namespace {

using namespace lx;
namespace fs = std::filesystem;

struct Data {
  fs::path dir;
  std::unique_ptr<vfs::Vfs> vfs;
  std::unique_ptr<tes3::World> world;
};

const Data& data() {
  static Data& d = *[] {
    auto* d = new Data;
    std::string t = (fs::temp_directory_path() / "lxbench-export-XXXXXX").string();
    d->dir = ::mkdtemp(t.data()) ? fs::path(t) : fs::temp_directory_path() / "lxbench-export";
    sample::write_sample(d->dir);
    d->vfs = std::make_unique<vfs::Vfs>(vfs::read_openmw_cfg(d->dir / std::string(sample::kConfigName)));
    d->world = std::make_unique<tes3::World>(tes3::World::load(*d->vfs));
    return d;
  }();
  return d;
}

tes3::CellSpec spec(int which) {
  return tes3::CellSpec::parse(which == 0 ? std::string(sample::kHallName) : std::string("0,0"));
}

scene::Scene build(int which) {
  const Data& d = data();
  tes3::ModelLibrary lib(*d.vfs);
  tes3::BuildReport report;
  tes3::BuildOptions o;
  o.radius = which == 0 ? 0 : 1;
  scene::Scene s = tes3::build_cell(*d.world, *d.vfs, lib, spec(which), o, report);
  s.camera = scene::frame_camera(s, scene::View::Auto, 16.0f / 9.0f);
  return s;
}

void BM_ExportCell(benchmark::State& state) {
  fs::path out = data().dir / "bench.glb";
  gltf::ExportOptions o;
  o.decode = tes3::texture_decoder();
  o.encode_png = [](uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba) { return image::encode_png(w, h, rgba); };
  gltf::ExportReport r;
  for (auto _ : state) {
    scene::Scene s = build(int(state.range(0)));
    r = gltf::write_gltf(s, out, o);
  }
  state.counters["MB"] = double(r.bytes) / 1e6;
  state.counters["textures"] = double(r.textures);
  state.counters["triangles"] = double(r.triangles);
}
BENCHMARK(BM_ExportCell)->Arg(0)->Arg(1)->ArgNames({"exterior"})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildAndRasterizeOnce(benchmark::State& state) {
  raster::RasterOptions o;
  o.width = 1280;
  o.height = 720;
  for (auto _ : state) {
    scene::Scene s = build(int(state.range(0)));
    std::unique_ptr<raster::Context> ctx = raster::Context::headless();
    raster::Renderer r(*ctx, s, tes3::texture_decoder());
    r.draw(s.camera, o);
    benchmark::DoNotOptimize(r.read());
  }
}
BENCHMARK(BM_BuildAndRasterizeOnce)->Arg(0)->Arg(1)->ArgNames({"exterior"})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
