// DXT decoding: lxengine's decoder beside libsquish's DecompressImage, both
// on one thread, on the same 1024x1024 texture compressed once by squish.
// Throughput is MB/s of RGBA8 output (4 MiB per decode).
#include <benchmark/benchmark.h>
#include <squish.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "formats/image/dxt.h"
#include "formats/image/squish_threads.h"

namespace {

using lx::image::BlockFormat;

constexpr int kSize = 1024;

// Gradients, rings and some noise, with a cut-out region so that DXT1 has
// 3-colour blocks as well as 4-colour ones.
std::vector<uint8_t> source_pixels() {
  std::vector<uint8_t> px(static_cast<size_t>(kSize) * kSize * 4);
  uint32_t noise = 12345;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      noise = noise * 1664525u + 1013904223u;
      uint8_t* p = &px[(static_cast<size_t>(y) * kSize + x) * 4];
      double r = std::hypot(x - kSize / 2.0, y - kSize / 2.0);
      p[0] = static_cast<uint8_t>(x / 4);
      p[1] = static_cast<uint8_t>(128 + 127 * std::sin(r / 9.0));
      p[2] = static_cast<uint8_t>((y / 4) ^ ((noise >> 24) & 15));
      p[3] = static_cast<uint8_t>(((x / 64 + y / 64) % 3 == 0) ? 0 : 255 - (noise >> 26));
    }
  return px;
}

const std::vector<uint8_t>& blocks(BlockFormat f) {
  auto make = [](int flags) {
    lx::image::set_squish_threads(1);
    static const std::vector<uint8_t> src = source_pixels();
    std::vector<uint8_t> b(static_cast<size_t>(squish::GetStorageRequirements(kSize, kSize, flags)));
    squish::CompressImage(src.data(), kSize, kSize, b.data(), flags | squish::kColourRangeFit);
    return b;
  };
  static const std::vector<uint8_t> dxt1 = make(squish::kDxt1), dxt5 = make(squish::kDxt5);
  return f == BlockFormat::Dxt1 ? dxt1 : dxt5;
}

void decode_ours(benchmark::State& state, BlockFormat f) {
  const std::vector<uint8_t>& b = blocks(f);
  std::vector<uint8_t> out(static_cast<size_t>(kSize) * kSize * 4);
  for (auto _ : state) {
    lx::image::decode_blocks(f, b, kSize, kSize, out.data(), kSize * 4);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(out.size()));
}

void decode_squish(benchmark::State& state, BlockFormat f) {
  const std::vector<uint8_t>& b = blocks(f);
  lx::image::set_squish_threads(1);  // DecompressImage is OpenMP-parallel in Debian's build
  std::vector<uint8_t> out(static_cast<size_t>(kSize) * kSize * 4);
  const int flag = f == BlockFormat::Dxt1 ? squish::kDxt1 : squish::kDxt5;
  for (auto _ : state) {
    squish::DecompressImage(out.data(), kSize, kSize, b.data(), flag);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(out.size()));
}

void BM_DecodeDxt1(benchmark::State& s) { decode_ours(s, BlockFormat::Dxt1); }
void BM_DecodeDxt5(benchmark::State& s) { decode_ours(s, BlockFormat::Dxt5); }
void BM_SquishDecompressDxt1(benchmark::State& s) { decode_squish(s, BlockFormat::Dxt1); }
void BM_SquishDecompressDxt5(benchmark::State& s) { decode_squish(s, BlockFormat::Dxt5); }

BENCHMARK(BM_DecodeDxt1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SquishDecompressDxt1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DecodeDxt5)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SquishDecompressDxt5)->Unit(benchmark::kMicrosecond);

}  // namespace
