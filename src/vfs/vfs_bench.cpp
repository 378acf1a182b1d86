// VFS lookups over a data folder holding the generated 10,000-file archive
// and some loose files (written once to a temporary folder).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "core/mapped_file.h"
#include "formats/bsa/synthetic_archive.h"
#include "vfs/vfs.h"

namespace {

namespace fs = std::filesystem;

struct VfsFixture {
  fs::path dir;
  std::vector<std::string> names;
  lx::vfs::Vfs vfs;
  VfsFixture() {
    std::string tmpl = (fs::temp_directory_path() / "lxbench-XXXXXX").string();
    dir = ::mkdtemp(tmpl.data());
    lx::write_file(dir / "synthetic.bsa", lx::bsa::synthetic_archive(10000, &names));
    fs::create_directories(dir / "Meshes" / "F");
    for (int i = 0; i < 100; ++i)
      lx::write_file(dir / "Meshes" / "F" / ("Loose_" + std::to_string(i) + ".NIF"), std::vector<uint8_t>(100, 1));
    lx::vfs::Config c;
    c.data_dirs = {dir};
    vfs = lx::vfs::Vfs(c);
  }
  ~VfsFixture() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

VfsFixture& fixture() {
  static VfsFixture f;
  return f;
}

void BM_VfsLookup(benchmark::State& state) {
  VfsFixture& f = fixture();
  size_t i = 0;
  for (auto _ : state) {
    bool found = f.vfs.exists(f.names[(i++ * 7919) % f.names.size()]);
    benchmark::DoNotOptimize(found);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_VfsLookup);

void BM_VfsResolveTexture(benchmark::State& state) {
  VfsFixture& f = fixture();
  std::vector<std::string> tex;
  for (const std::string& n : f.names)
    if (n.starts_with("textures\\")) tex.push_back("C:\\Work\\Data Files\\" + n.substr(0, n.size() - 3) + "tga");
  size_t i = 0;
  for (auto _ : state) {
    auto r = f.vfs.resolve_texture(tex[i++ % tex.size()]);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_VfsResolveTexture);

}  // namespace
