// lx map as a user runs it: the lx binary in a child process, wall time and
// peak resident memory from wait4, on the sample exterior (9 cells) and on
// the synthetic Morrowind-sized plugin (1,400 LAND cells, formats/esm/
// synthetic.h) at a quarter and at full size. From the sample's figures, the
// projected time for Morrowind's ~1,800 exterior cells on 1 machine and on
// 50 (one shard each): cells / rate, plus a shard's fixed cost (loading the
// data, a GL context) and the merge. Counters:
//   cells_per_s, peak_rss_MiB; per_cell_s, shard_overhead_s, merge_s,
//   proj_1800_1_min, proj_1800_50_min.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mapped_file.h"
#include "sample/sample.h"

extern char** environ;

namespace {

using namespace lx;
namespace fs = std::filesystem;

struct Run {
  double seconds = 0;
  double peak_mib = 0;
  nlohmann::json out;  // the --json summary
  bool ok = false;
};

fs::path temp_dir(const char* name) {
  std::string t = (fs::temp_directory_path() / (std::string(name) + "-XXXXXX")).string();
  return ::mkdtemp(t.data()) ? fs::path(t) : fs::temp_directory_path() / name;
}

Run run_lx(std::vector<std::string> args, const fs::path& stdout_file) {
  args.insert(args.begin(), LX_BINARY);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string err = stdout_file.string() + ".stderr";  // the warnings of data with missing textures
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Run r;
  auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, LX_BINARY, &fa, nullptr, argv.data(), environ) != 0) return r;
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  posix_spawn_file_actions_destroy(&fa);
  r.peak_mib = double(ru.ru_maxrss) / 1024.0;  // kilobytes on Linux
  r.ok = WIFEXITED(status) && WEXITSTATUS(status) <= 1;
  try {
    r.out = nlohmann::json::parse(read_file(stdout_file));
  } catch (const std::exception&) {
    r.ok = false;
  }
  return r;
}

const fs::path& sample_cfg() {
  static fs::path cfg = [] {
    fs::path d = temp_dir("lxbench-map-sample");
    sample::write_sample(d);
    return d / std::string(sample::kConfigName);
  }();
  return cfg;
}

Run map_sample(const std::string& renderer, std::vector<std::string> extra = {}) {
  fs::path out = temp_dir("lxbench-map");
  std::vector<std::string> args{"map",     "--quiet", "--json", "--openmw-cfg", sample_cfg().string(),
                                "--out",   (out / "m").string(), "--renderer", renderer};
  args.insert(args.end(), extra.begin(), extra.end());
  Run r = run_lx(args, out / "summary.json");
  fs::remove_all(out);
  return r;
}

void BM_MapSampleExterior(benchmark::State& state) {
  const std::string renderer = state.range(0) == 0 ? "raster" : "trace";
  Run last;
  for (auto _ : state) {
    last = map_sample(renderer);
    if (!last.ok) return state.SkipWithError("lx map failed");
    state.SetIterationTime(last.seconds);
  }
  double cells = last.out["cells"].get<double>();
  state.counters["cells"] = cells;
  state.counters["cells_per_s"] = cells / last.seconds;
  state.counters["peak_rss_MiB"] = last.peak_mib;
  state.SetLabel(renderer);
}
BENCHMARK(BM_MapSampleExterior)->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kSecond)->Iterations(3);

// A shard of one block against the whole map, both on the sample: what a
// cell costs, what a shard costs before its first cell, and the merge.
void BM_MapShardProjection(benchmark::State& state) {
  Run whole, one;
  for (auto _ : state) {
    whole = map_sample("raster");
    one = map_sample("raster", {"--shard", "0/9"});
    if (!whole.ok || !one.ok) return state.SkipWithError("lx map failed");
    state.SetIterationTime(whole.seconds);
  }
  double merge = whole.out["merge"]["seconds"].get<double>();
  double per_cell = (whole.seconds - merge - one.seconds) / 8.0;
  double overhead = std::max(0.0, one.seconds - per_cell);
  state.counters["per_cell_s"] = per_cell;
  state.counters["shard_overhead_s"] = overhead;
  state.counters["merge_s"] = merge;
  state.counters["proj_1800_1_min"] = (overhead + 1800 * per_cell + merge) / 60.0;
  state.counters["proj_1800_50_min"] = (overhead + std::ceil(1800.0 / 50.0) * per_cell + merge) / 60.0;
}
BENCHMARK(BM_MapShardProjection)->UseManualTime()->Unit(benchmark::kSecond)->Iterations(3);

// The synthetic plugin at scale/100, mapped at 128 px per cell (blocks of
// 2x2 cells), end to end; then a shard of two blocks of the same plugin:
// the part of the peak that loading the data takes.
void BM_MapSynthetic(benchmark::State& state) {
  double scale = double(state.range(0)) / 100.0;
  fs::path dir = temp_dir("lxbench-map-synthetic");
  Run gen = run_lx({"esm", "generate", (dir / "synthetic.esm").string(), "--scale", std::to_string(scale), "--json"},
                   dir / "gen.json");
  if (!gen.ok) return state.SkipWithError("lx esm generate failed");
  std::vector<std::string> base{"map", "--quiet", "--json", "--data", dir.string(), "--content", "synthetic.esm",
                                "--px-per-cell", "128"};
  Run whole, part;
  for (auto _ : state) {
    fs::remove_all(dir / "map");
    std::vector<std::string> a = base;
    a.insert(a.end(), {"--out", (dir / "map").string()});
    whole = run_lx(a, dir / "whole.json");
    if (!whole.ok) return state.SkipWithError("lx map failed");
    state.SetIterationTime(whole.seconds);
  }
  size_t blocks = whole.out["blocks"].get<size_t>();
  std::vector<std::string> a = base;
  a.insert(a.end(), {"--out", (dir / "part").string(), "--shard", "0/" + std::to_string(std::max<size_t>(1, blocks / 2))});
  part = run_lx(a, dir / "part.json");
  state.counters["cells"] = whole.out["cells"].get<double>();
  state.counters["blocks"] = double(blocks);
  state.counters["cells_per_s"] = whole.out["cells"].get<double>() / whole.seconds;
  state.counters["peak_rss_MiB"] = whole.peak_mib;
  state.counters["two_block_peak_MiB"] = part.ok ? part.peak_mib : -1.0;
  fs::remove_all(dir);
}
BENCHMARK(BM_MapSynthetic)->Arg(25)->Arg(100)->UseManualTime()->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
