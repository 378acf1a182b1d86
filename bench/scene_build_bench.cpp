// Cell to scene: the sample hall (150 references, 25 models in a BSA) and a
// generated cell of 2,000 references over 200 distinct loose NIF models.
// Cold: a new ModelLibrary each iteration, so every model is read through
// the VFS and parsed (the files themselves sit in the OS page cache). Warm:
// one library kept across iterations, so only placement is left.
#include <benchmark/benchmark.h>

#include <stdlib.h>

#include <filesystem>

#include "core/mapped_file.h"
#include "formats/esm/cell.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/nif/builder.h"
#include "sample/sample.h"
#include "tes3/cell_builder.h"
#include "vfs/vfs.h"

namespace {

using namespace lx;

// A folder under the system temp folder, removed at exit.
struct TempDir {
  std::filesystem::path path = [] {
    std::string t = (std::filesystem::temp_directory_path() / "lxbench-XXXXXX").string();
    return std::filesystem::path(::mkdtemp(t.data()) ? t : t);
  }();
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& s) const { return path / s; }
};

struct Data {
  TempDir dir;
  std::unique_ptr<vfs::Vfs> vfs;
  std::unique_ptr<tes3::World> world;
  std::string cell;
};

Data& sample_hall() {
  // Built in place: a copy of Data would remove the folder with the original.
  static Data& d = *[] {
    auto* dp = new Data;
    Data& d = *dp;
    sample::write_sample(d.dir.path);
    vfs::Config cfg = vfs::read_openmw_cfg(d.dir / std::string(sample::kConfigName));
    d.vfs = std::make_unique<vfs::Vfs>(cfg);
    d.world = std::make_unique<tes3::World>(tes3::World::load(*d.vfs));
    d.cell = std::string(sample::kHallName);
    return dp;
  }();
  return d;
}

// 200 models (cylinders of 12 to 48 segments: 48 to 192 triangles each),
// 2,000 references on a 45 x 45 grid, each model placed ten times.
Data& generated_cell() {
  static Data& d = *[] {
    auto* dp = new Data;
    Data& d = *dp;
    std::filesystem::path data = d.dir / "Data";
    std::filesystem::create_directories(data / "meshes/gen");
    esm::Header h;
    h.file_type = esm::file_type::kEsm;
    esm::PluginWriter w(h);
    for (int m = 0; m < 200; ++m) {
      nif::Builder b;
      b.add_shape(b.root(), "Body", nif::make_cylinder(8.0f + m % 17, 30.0f + m % 23, 12 + m % 37));
      write_file(data / ("meshes/gen/m" + std::to_string(m) + ".nif"), b.write());
      esm::Object o;
      o.type = "STAT";
      o.id = "gen_" + std::to_string(m);
      o.model = "gen\\m" + std::to_string(m) + ".nif";
      w.add(o);
    }
    esm::Cell c;
    c.name = "Generated Hall";
    c.flags = esm::cell_flags::kInterior;
    for (uint32_t i = 0; i < 2000; ++i) {
      esm::CellRef r;
      r.ref_num = {i + 1, 0};
      r.id = "gen_" + std::to_string(i % 200);
      r.pos.pos = {float(i % 45) * 64.0f, float(i / 45) * 64.0f, 0.0f};
      r.pos.rot = {0.0f, 0.0f, float(i) * 0.1f};
      c.refs.push_back(r);
    }
    w.add(c);
    write_file(data / "gen.esm", w.finish());
    vfs::Config cfg;
    cfg.data_dirs = {data};
    cfg.content = {"gen.esm"};
    d.vfs = std::make_unique<vfs::Vfs>(cfg);
    d.world = std::make_unique<tes3::World>(tes3::World::load(*d.vfs));
    d.cell = "Generated Hall";
    return dp;
  }();
  return d;
}

void build(benchmark::State& state, Data& d, bool warm) {
  tes3::CellSpec spec = tes3::CellSpec::parse(d.cell);
  auto kept = std::make_unique<tes3::ModelLibrary>(*d.vfs);
  size_t instances = 0, refs = 0;
  for (auto _ : state) {
    if (!warm) kept = std::make_unique<tes3::ModelLibrary>(*d.vfs);
    tes3::BuildReport report;
    scene::Scene s = tes3::build_cell(*d.world, *d.vfs, *kept, spec, {}, report);
    instances = s.instances.size();
    refs = report.references;
    benchmark::DoNotOptimize(s.instances.data());
  }
  state.counters["references"] = double(refs);
  state.counters["instances"] = double(instances);
  state.counters["refs/s"] = benchmark::Counter(double(refs) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SceneBuildHallCold(benchmark::State& s) { build(s, sample_hall(), false); }
void BM_SceneBuildHallWarm(benchmark::State& s) { build(s, sample_hall(), true); }
void BM_SceneBuild2000RefsCold(benchmark::State& s) { build(s, generated_cell(), false); }
void BM_SceneBuild2000RefsWarm(benchmark::State& s) { build(s, generated_cell(), true); }
BENCHMARK(BM_SceneBuildHallCold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SceneBuildHallWarm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SceneBuild2000RefsCold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SceneBuild2000RefsWarm)->Unit(benchmark::kMillisecond);

}  // namespace
