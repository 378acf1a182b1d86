// The tracer's texture lookup (texture_cache.h's sample_texture) alone: a
// 256 x 256 texture with its mip chain, lookups at nearby UVs (as the
// pixels of a camera-ray packet make them) between two levels, so each is a
// full trilinear filter of eight texels. Counter: lookups/s. Texturing was a
// quarter of the sample hall's primary-ray time (#13). BM_SampleTextureLanes
// makes the same lookups through the eight-lane path.
#include <benchmark/benchmark.h>

#include <vector>

#include "trace/sampler.h"
#include "trace/texture_cache.h"

namespace {

using namespace lx;
using namespace lx::trace;

void BM_SampleTextureTrilinear(benchmark::State& state) {
  Texture::Level top{256, 256, std::vector<uint8_t>(256 * 256 * 4)};
  for (size_t i = 0; i < top.rgba.size(); ++i) top.rgba[i] = static_cast<uint8_t>(mix64(i) & 255);
  Texture t;
  t.levels = build_mip_chain(std::move(top));
  scene::TextureBinding b;  // repeat, linear, mipmapped
  std::vector<glm::vec2> uv(4096);
  for (size_t i = 0; i < uv.size(); ++i)
    uv[i] = glm::vec2(0.3f, 1.7f) + glm::vec2(static_cast<float>(i % 64), static_cast<float>(i / 64)) / 512.0f;
  const float lod = static_cast<float>(state.range(0)) / 4.0f;
  for (auto _ : state)
    for (const glm::vec2& p : uv) benchmark::DoNotOptimize(sample_texture(t, p, lod, b));
  state.counters["lookups/s"] = benchmark::Counter(double(uv.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SampleTextureTrilinear)->Arg(0)->Arg(5);

// The same lookups through sample_texture_lanes, 16 at a time as a camera
// packet's lanes make them (eight-lane AVX2 gathers where the CPU has them).
void BM_SampleTextureLanes(benchmark::State& state) {
  Texture::Level top{256, 256, std::vector<uint8_t>(256 * 256 * 4)};
  for (size_t i = 0; i < top.rgba.size(); ++i) top.rgba[i] = static_cast<uint8_t>(mix64(i) & 255);
  Texture t;
  t.levels = build_mip_chain(std::move(top));
  scene::TextureBinding b;
  std::vector<glm::vec2> uv(4096);
  for (size_t i = 0; i < uv.size(); ++i)
    uv[i] = glm::vec2(0.3f, 1.7f) + glm::vec2(static_cast<float>(i % 64), static_cast<float>(i / 64)) / 512.0f;
  std::vector<float> lod(uv.size(), static_cast<float>(state.range(0)) / 4.0f);
  std::vector<glm::vec4> out(uv.size());
  for (auto _ : state) {
    for (size_t i = 0; i < uv.size(); i += 16) sample_texture_lanes(t, b, &uv[i], &lod[i], 16, &out[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["lookups/s"] = benchmark::Counter(double(uv.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SampleTextureLanes)->Arg(0)->Arg(5);

}  // namespace
