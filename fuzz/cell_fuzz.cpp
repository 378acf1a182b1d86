// The fuzzed bytes as a plugin loaded after the sample master, over the
// sample archive: the merged world, then every one of its cells built into a
// scene (references, models from the archive, lights, terrain).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/error.h"
#include "formats/esm/plugin.h"
#include "sample/sample.h"
#include "tes3/cell_builder.h"
#include "tes3/world.h"
#include "vfs/vfs.h"

namespace {
std::filesystem::path g_dir;  // the sample's files, removed at exit
std::vector<uint8_t> g_master;
std::unique_ptr<lx::vfs::Vfs> g_vfs;
std::unique_ptr<lx::tes3::ModelLibrary> g_models;  // the archive never changes: parse its models once
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using namespace lx;
  sample::Generated g = sample::generate();
  g_master = g.file(sample::kEsmName)->bytes;
  std::string tmpl = (std::filesystem::temp_directory_path() / "lx_fuzz_cell-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) std::abort();
  g_dir = tmpl;
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(g_dir, ec);
  });
  sample::write_generated(g, g_dir, {.force = true});
  vfs::Config cfg;
  cfg.data_dirs = {g_dir};
  cfg.archives = {std::string(sample::kBsaName)};
  g_vfs = std::make_unique<vfs::Vfs>(cfg);
  if (!g_vfs->errors().empty()) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lx;
  // Missing models the input names are cached too: start afresh now and
  // then so that the cache does not grow without bound.
  static size_t runs = 0;
  if (!g_models || ++runs % 512 == 0) g_models = std::make_unique<tes3::ModelLibrary>(*g_vfs);
  try {
    std::vector<esm::Plugin> plugins;
    plugins.push_back(esm::Plugin::view(g_master, std::string(sample::kEsmName)));
    plugins.push_back(esm::Plugin::view(Bytes(data, size), "fuzz.esp"));
    tes3::World world = tes3::World::merge(std::move(plugins));
    for (const tes3::MergedCell* c : world.cells()) {
      tes3::CellSpec spec;
      if (c->interior())
        spec.name = c->header.name;
      else
        spec.grid = {{c->header.grid_x, c->header.grid_y}};
      try {
        tes3::BuildReport report;
        (void)tes3::build_cell(world, *g_vfs, *g_models, spec, {}, report);
      } catch (const Error&) {  // this cell only
      }
    }
  } catch (const Error&) {
  }
  return 0;
}
