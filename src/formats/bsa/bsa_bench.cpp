// Archive lookups and reads on a generated 10,000-file archive, in memory.
// Read BM_BsaExtract against BM_Memcpy from the same run.
#include <benchmark/benchmark.h>

#include "formats/bsa/archive.h"
#include "formats/bsa/synthetic_archive.h"

namespace {

struct Fixture {
  std::vector<std::string> names;
  lx::bsa::Archive archive;
  std::vector<uint32_t> order;  // random existing entries
  Fixture() : archive(make(names)) {
    uint64_t s = 12345;
    for (int i = 0; i < 4096; ++i) {
      s = s * 6364136223846793005ull + 1;
      order.push_back(static_cast<uint32_t>((s >> 33) % names.size()));
    }
  }
  static lx::bsa::Archive make(std::vector<std::string>& names) {
    return lx::bsa::Archive::from_bytes(lx::bsa::synthetic_archive(10000, &names), "synthetic.bsa");
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_BsaLookup(benchmark::State& state) {
  Fixture& f = fixture();
  size_t i = 0;
  for (auto _ : state) {
    const lx::bsa::Entry* e = f.archive.find(f.names[f.order[i++ & 4095]]);
    benchmark::DoNotOptimize(e);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_BsaLookup);

// The same lookups with the names as a plugin may spell them.
void BM_BsaLookupMixedCase(benchmark::State& state) {
  Fixture& f = fixture();
  std::vector<std::string> queries;
  for (uint32_t k : f.order) {
    std::string q = f.names[k];
    for (size_t c = 0; c < q.size(); c += 3) q[c] = q[c] == '\\' ? '/' : static_cast<char>(std::toupper(q[c]));
    queries.push_back(q);
  }
  size_t i = 0;
  for (auto _ : state) {
    const lx::bsa::Entry* e = f.archive.find(queries[i++ & 4095]);
    benchmark::DoNotOptimize(e);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_BsaLookupMixedCase);

void BM_BsaExtract(benchmark::State& state) {
  Fixture& f = fixture();
  std::vector<char> buf(1 << 16);
  uint64_t total = 0;
  for (const auto& e : f.archive.entries()) total += e.size;
  for (auto _ : state) {
    for (const auto& e : f.archive.entries()) {
      auto s = f.archive.open(e);
      s->read(buf.data(), e.size);
      benchmark::DoNotOptimize(buf.data());
    }
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * total));
  state.counters["files"] = static_cast<double>(f.archive.size());
}
BENCHMARK(BM_BsaExtract)->Unit(benchmark::kMillisecond);

// Parsing and indexing the whole archive (what opening Morrowind.bsa costs).
void BM_BsaOpen(benchmark::State& state) {
  std::vector<uint8_t> bytes = lx::bsa::synthetic_archive(10000);
  auto file = std::make_shared<const lx::MappedFile>(lx::MappedFile::from_bytes(bytes));
  for (auto _ : state) {
    lx::bsa::Archive a = lx::bsa::Archive::from_file(file, "synthetic.bsa");
    benchmark::DoNotOptimize(a.size());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * 10000));
}
BENCHMARK(BM_BsaOpen)->Unit(benchmark::kMillisecond);

}  // namespace
