// NIF parse, write and model-view throughput: over the realdata NIFs and
// over a generated 200,000-triangle model. Compare with BM_Memcpy.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/mapped_file.h"
#include "formats/nif/builder.h"
#include "formats/nif/model.h"

namespace {

namespace fs = std::filesystem;
using namespace lx::nif;

// $LX_REALDATA, else ../shared/realdata beside the checkout (found from
// this file's path: the bench target has no LX_SOURCE_DIR).
fs::path realdata() {
  if (const char* env = std::getenv("LX_REALDATA"); env && *env) return env;
  return fs::path(__FILE__).parent_path() / ".." / ".." / ".." / ".." / "shared" / "realdata";
}

std::vector<std::vector<uint8_t>> load_realdata() {
  std::vector<std::vector<uint8_t>> out;
  fs::path dir = realdata() / "nif";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().string().find("not_4.0.0.2") != std::string::npos) continue;
    auto ext = e.path().extension().string();
    if (ext != ".nif" && ext != ".kf") continue;
    out.push_back(lx::read_file(e.path()));
  }
  return out;
}

const std::vector<std::vector<uint8_t>>& realdata_files() {
  static const auto files = load_realdata();
  return files;
}

// A terrain-like grid split into shapes that fit 16-bit indices: four
// shapes of 125 × 200 quads, 200,000 triangles in all, with normals, UVs
// and a texture each.
const std::vector<uint8_t>& generated_model() {
  static const std::vector<uint8_t> bytes = [] {
    Builder b;
    constexpr int kW = 125, kH = 200;
    for (int part = 0; part < 4; ++part) {
      Mesh m;
      m.uv_sets.resize(1);
      for (int y = 0; y <= kH; ++y)
        for (int x = 0; x <= kW; ++x) {
          float fx = static_cast<float>(x + part * kW), fy = static_cast<float>(y);
          m.positions.push_back({fx * 16, fy * 16, 40 * std::sin(fx * 0.1f) * std::cos(fy * 0.07f)});
          m.normals.push_back({0, 0, 1});
          m.uv_sets[0].push_back({fx / 8, fy / 8});
        }
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          auto i = static_cast<uint16_t>(y * (kW + 1) + x);
          auto right = static_cast<uint16_t>(i + 1), up = static_cast<uint16_t>(i + kW + 1),
               diag = static_cast<uint16_t>(i + kW + 2);
          m.triangles.push_back({i, right, diag});
          m.triangles.push_back({i, diag, up});
        }
      auto s = b.add_shape(b.root(), "grid " + std::to_string(part), m);
      b.add_texture(s, "tx_ground_" + std::to_string(part) + ".dds");
    }
    return b.write();
  }();
  return bytes;
}

void BM_NifParseRealdata(benchmark::State& state) {
  const auto& files = realdata_files();
  if (files.empty()) {
    state.SkipWithError("realdata folder absent (set LX_REALDATA)");
    return;
  }
  size_t bytes = 0;
  for (const auto& f : files) bytes += f.size();
  for (auto _ : state)
    for (const auto& f : files) {
      File file = File::read(f);
      benchmark::DoNotOptimize(file.blocks.data());
    }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.counters["files"] = static_cast<double>(files.size());
}
BENCHMARK(BM_NifParseRealdata);

void BM_NifParseGenerated200k(benchmark::State& state) {
  const auto& bytes = generated_model();
  for (auto _ : state) {
    File file = File::read(bytes);
    benchmark::DoNotOptimize(file.blocks.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
  state.counters["MiB"] = static_cast<double>(bytes.size()) / (1 << 20);
}
BENCHMARK(BM_NifParseGenerated200k)->Unit(benchmark::kMillisecond);

void BM_NifWriteGenerated200k(benchmark::State& state) {
  File file = File::read(generated_model());
  size_t n = 0;
  for (auto _ : state) {
    auto out = file.write();
    n = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_NifWriteGenerated200k)->Unit(benchmark::kMillisecond);

void BM_NifModelViewGenerated200k(benchmark::State& state) {
  File file = File::read(generated_model());
  size_t triangles = 0;
  for (auto _ : state) {
    Model m = build_model(file);
    triangles = m.triangle_count();
    benchmark::DoNotOptimize(m.shapes.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * triangles));
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_NifModelViewGenerated200k)->Unit(benchmark::kMillisecond);

void BM_NifModelViewRealdata(benchmark::State& state) {
  const auto& files = realdata_files();
  if (files.empty()) {
    state.SkipWithError("realdata folder absent (set LX_REALDATA)");
    return;
  }
  std::vector<File> parsed;
  for (const auto& f : files) parsed.push_back(File::read(f));
  size_t triangles = 0;
  for (auto _ : state) {
    triangles = 0;
    for (const File& f : parsed) {
      Model m = build_model(f);
      triangles += m.triangle_count();
      benchmark::DoNotOptimize(m.shapes.data());
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * triangles));
}
BENCHMARK(BM_NifModelViewRealdata);

}  // namespace
