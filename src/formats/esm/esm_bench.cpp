// ESM throughput on the synthetic Morrowind-sized plugin (about 80 MiB,
// 48,000 records), generated once in memory. Read BM_EsmIndex against
// BM_Memcpy/83886080 from the same run.
#include <benchmark/benchmark.h>

#include "formats/esm/cell.h"
#include "formats/esm/plugin.h"
#include "formats/esm/plugin_writer.h"
#include "formats/esm/synthetic.h"

namespace {

using namespace lx::esm;

const std::vector<uint8_t>& synthetic_plugin() {
  static const std::vector<uint8_t> bytes = generate_synthetic_plugin({1, 1.0});
  return bytes;
}

// The index pass: every record and subrecord header checked, IDs hashed.
void BM_EsmIndex(benchmark::State& state) {
  const auto& bytes = synthetic_plugin();
  size_t records = 0, heap = 0;
  for (auto _ : state) {
    Plugin p = Plugin::view(bytes, "synthetic.esm");
    records = p.size();
    heap = p.index_heap_bytes();
    benchmark::DoNotOptimize(records);
  }
  const auto it = static_cast<int64_t>(state.iterations());
  state.SetBytesProcessed(it * static_cast<int64_t>(bytes.size()));
  state.counters["records/s"] = benchmark::Counter(static_cast<double>(records) * it, benchmark::Counter::kIsRate);
  state.counters["records"] = static_cast<double>(records);
  state.counters["heap_B/record"] = static_cast<double>(heap) / static_cast<double>(records);
}
BENCHMARK(BM_EsmIndex)->Unit(benchmark::kMillisecond);

// Typed decode of every CELL and every reference in it, on one core.
void BM_EsmDecodeCells(benchmark::State& state) {
  const auto& bytes = synthetic_plugin();
  Plugin p = Plugin::view(bytes, "synthetic.esm");
  size_t cells = 0, refs = 0, cell_bytes = 0;
  for (auto _ : state) {
    cells = refs = cell_bytes = 0;
    p.for_each(Cell::kType, [&](const RecordView& r) {
      Cell c = Cell::load(r);
      ++cells;
      refs += c.refs.size();
      cell_bytes += r.raw().size();
      benchmark::DoNotOptimize(c.refs.data());
    });
  }
  const auto it = static_cast<int64_t>(state.iterations());
  state.SetBytesProcessed(it * static_cast<int64_t>(cell_bytes));
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["refs"] = static_cast<double>(refs);
  state.counters["refs/s"] = benchmark::Counter(static_cast<double>(refs) * it, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EsmDecodeCells)->Unit(benchmark::kMillisecond);

// Writing the plugin back unchanged (every record copied raw), into a
// buffer reused across iterations so that page faults are not what is timed.
void BM_EsmWritePlugin(benchmark::State& state) {
  const auto& bytes = synthetic_plugin();
  Plugin p = Plugin::view(bytes, "synthetic.esm");
  std::vector<uint8_t> out;
  for (auto _ : state) {
    write_plugin(p, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes.size()));
}
BENCHMARK(BM_EsmWritePlugin)->Unit(benchmark::kMillisecond);

}  // namespace
