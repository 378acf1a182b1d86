// Real mods (realdata mods/: OAAB's Construction Set plugins and NifSkope
// meshes): lx check over every cell, the cold and warm scene build of the
// largest real cell, and the rasterizer's warm frame at each of the three
// views OpenMW 0.47 drew (reference_openmw/cameras.json: same camera, size
// and light mode `all`), with OpenMW's own warm frame time beside it where
// one was measured on this kind of machine (llvmpipe, 2 cores). Skipped with
// a message when the realdata folder is absent.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "raster/context.h"
#include "raster/renderer.h"
#include "scene/camera.h"
#include "tes3/cell_builder.h"
#include "tes3/content_check.h"
#include "tes3/textures.h"
#include "vfs/vfs.h"

namespace {

using namespace lx;
namespace fs = std::filesystem;

fs::path realdata() {
  if (const char* env = std::getenv("LX_REALDATA"); env && *env) return env;
  fs::path p = fs::path(LX_SOURCE_DIR) / ".." / "shared" / "realdata";
  return fs::is_directory(p) ? p : fs::path{};
}

struct Oaab {
  std::unique_ptr<vfs::Vfs> vfs;
  std::unique_ptr<tes3::World> world;
};

Oaab load_oaab() {
  vfs::Config cfg;
  cfg.data_dirs = {realdata() / "mods/oaab/Data Files"};
  cfg.content = {"OAAB_Data.esm", "OAAB_Cells.ESP"};
  Oaab o;
  o.vfs = std::make_unique<vfs::Vfs>(cfg);
  o.world = std::make_unique<tes3::World>(tes3::World::load(*o.vfs));
  return o;
}

const Oaab* oaab() {
  static Oaab* o = [] { return fs::is_directory(realdata() / "mods/oaab") ? new Oaab(load_oaab()) : nullptr; }();
  return o;
}

// The whole of `lx check` on OAAB: plugins indexed and merged, then every
// cell of both plugins checked, each model read once (all cores).
void BM_CheckRealMods(benchmark::State& state) {
  if (!oaab()) return state.SkipWithError("realdata mods/oaab absent");
  size_t models = 0, cells = 0;
  for (auto _ : state) {
    Oaab o = load_oaab();
    tes3::ModelLibrary lib(*o.vfs);
    tes3::ContentCheck c = tes3::check_content(*o.world, *o.vfs, lib);
    models = c.models_read;
    cells = c.cells.size();
  }
  state.counters["cells"] = double(cells);
  state.counters["models"] = double(models);
}

// OAAB_Dwemer: 706 references, 319 models present, 22 lights. Cold: a new
// model library each iteration (every NIF parsed); warm: placement only.
void BM_RealCellBuild(benchmark::State& state) {
  if (!oaab()) return state.SkipWithError("realdata mods/oaab absent");
  bool warm = state.range(0) != 0;
  tes3::ModelLibrary kept(*oaab()->vfs);
  size_t instances = 0;
  for (auto _ : state) {
    tes3::ModelLibrary fresh(*oaab()->vfs);
    tes3::BuildReport report;
    scene::Scene s = tes3::build_cell(*oaab()->world, *oaab()->vfs, warm ? kept : fresh,
                                      tes3::CellSpec::parse("OAAB_Dwemer"), {}, report);
    instances = s.instances.size();
  }
  state.counters["instances"] = double(instances);
}

// OpenMW 0.47's warm frame times at these views on this kind of machine
// (llvmpipe, 800x450, 2 cores; issue #16), where measured.
const std::map<std::string, double> kOpenMwMs = {{"oaab_dwemer_D1", 35.9}};

void BM_ReferenceViewWarmFrame(benchmark::State& state) {
  if (!oaab()) return state.SkipWithError("realdata mods/oaab absent");
  std::ifstream in(realdata() / "mods/reference_openmw/cameras.json");
  const nlohmann::json view = nlohmann::json::parse(in)["views"][size_t(state.range(0))];
  state.SetLabel(view["name"].get<std::string>());
  tes3::ModelLibrary lib(*oaab()->vfs);
  tes3::BuildReport report;
  scene::Scene s =
      tes3::build_cell(*oaab()->world, *oaab()->vfs, lib, tes3::CellSpec::parse(view["cell"].get<std::string>()), {}, report);
  auto p = [](const nlohmann::json& v) { return glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>()); };
  scene::Camera cam = scene::look_at(s, p(view["eye"]), p(view["look_at"]), view["vertical_fov_deg"].get<float>());
  static std::unique_ptr<raster::Context> ctx = raster::Context::headless();
  raster::Renderer r(*ctx, s, tes3::texture_decoder());
  raster::RasterOptions o;
  o.width = view["width"].get<int>();
  o.height = view["height"].get<int>();
  o.light_mode = scene::LightMode::All;
  r.draw(cam, o);  // programs and textures, before the clock
  for (auto _ : state) r.draw(cam, o);
  state.counters["draws"] = double(r.stats().draw_calls);
  state.counters["lights"] = double(s.lights.size());
  state.counters["triangles"] = double(s.triangle_count());
  if (auto it = kOpenMwMs.find(view["name"].get<std::string>()); it != kOpenMwMs.end())
    state.counters["openmw_ms"] = it->second;
}

BENCHMARK(BM_CheckRealMods)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RealCellBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReferenceViewWarmFrame)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
