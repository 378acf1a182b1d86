#include "trace/texture_cache.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include <immintrin.h>

#include <tbb/parallel_for.h>

#include "core/error.h"
#include "trace/clones.h"

namespace lx::trace {

namespace {

inline uint32_t wrap(int32_t i, uint32_t n, bool repeat) {
  const auto w = static_cast<int32_t>(n);
  if (repeat) {
    // After reduce(), repeating texel indices lie in [-1, n]: one add or
    // subtract of a period, which the compiler turns into conditional moves
    // (a general modulo, or 64-bit indices, cost a sixth of a lookup).
    int32_t r = i < 0 ? i + w : i;
    return static_cast<uint32_t>(r >= w ? r - w : r);
  }
  return static_cast<uint32_t>(std::clamp<int32_t>(i, 0, w - 1));
}

// Texel coordinates are reduced first: into [0, 1] (repeat), which keeps
// indices within a period of [0, n) (wrap()), or to [-1, 2] (clamp), which
// keeps them small enough for int32_t.
inline float reduce(float u, bool repeat) {
  if (!std::isfinite(u)) return 0.0f;
  if (repeat) return u - std::floor(u);
  return std::clamp(u, -1.0f, 2.0f);
}

// Bilinear and trilinear filtering in one SSE register per RGBA value (a
// glm::vec4 crosses calls in two registers and went through the stack at
// every step), on texel values 0..255: the bytes widen to floats in three
// instructions, and one scaling by 1/255 at the end of a lookup replaces a
// table load per channel and texel; the nearest filter reads texels the same
// way. lerp4 is glm::mix's a * (1 - t) + b * t.
inline __m128 texel4(const Texture::Level& l, uint32_t x, uint32_t y) {
  const uint8_t* p = l.rgba.data() + (static_cast<size_t>(y) * l.width + x) * 4;
  int32_t word;
  std::memcpy(&word, p, 4);
  const __m128i zero = _mm_setzero_si128();
  __m128i v = _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(word), zero), zero);
  return _mm_cvtepi32_ps(v);
}

inline __m128 lerp4(__m128 a, __m128 b, float t) {
  return _mm_add_ps(_mm_mul_ps(a, _mm_set1_ps(1.0f - t)), _mm_mul_ps(b, _mm_set1_ps(t)));
}

// From 0..255 to 0..1: a multiply by the rounded 1/255 rather than a
// division (its latency ended every lookup); within an ulp of v / 255, and
// 255 still gives exactly 1.
inline glm::vec4 to_vec4(__m128 v) {
  alignas(16) float f[4];
  _mm_store_ps(f, _mm_mul_ps(v, _mm_set1_ps(1.0f / 255.0f)));
  return {f[0], f[1], f[2], f[3]};
}

inline __m128 bilinear(const Texture::Level& l, glm::vec2 uv, const scene::TextureBinding& b) {
  float x = uv.x * l.width - 0.5f, y = uv.y * l.height - 0.5f;
  float fx0 = std::floor(x), fy0 = std::floor(y);
  float fx = x - fx0, fy = y - fy0;
  auto x0 = static_cast<int32_t>(fx0), y0 = static_cast<int32_t>(fy0);
  uint32_t xa = wrap(x0, l.width, b.wrap_s), xb = wrap(x0 + 1, l.width, b.wrap_s);
  uint32_t ya = wrap(y0, l.height, b.wrap_t), yb = wrap(y0 + 1, l.height, b.wrap_t);
  __m128 top = lerp4(texel4(l, xa, ya), texel4(l, xb, ya), fx);
  __m128 bottom = lerp4(texel4(l, xa, yb), texel4(l, xb, yb), fx);
  return lerp4(top, bottom, fy);
}

glm::vec4 nearest(const Texture::Level& l, glm::vec2 uv, const scene::TextureBinding& b) {
  auto x = static_cast<int32_t>(std::floor(uv.x * l.width));
  auto y = static_cast<int32_t>(std::floor(uv.y * l.height));
  return to_vec4(texel4(l, wrap(x, l.width, b.wrap_s), wrap(y, l.height, b.wrap_t)));
}

void check_level(const scene::TextureLevel& l, size_t i, uint32_t want_w, uint32_t want_h) {
  if (l.width == 0 || l.height == 0 || l.width > 16384 || l.height > 16384)
    throw FormatError("level " + std::to_string(i) + " is " + std::to_string(l.width) + "x" + std::to_string(l.height));
  if (i > 0 && (l.width != want_w || l.height != want_h))
    throw FormatError("level " + std::to_string(i) + " is " + std::to_string(l.width) + "x" + std::to_string(l.height) +
                      ", expected " + std::to_string(want_w) + "x" + std::to_string(want_h));
  size_t need = static_cast<size_t>(l.width) * l.height * 4;
  if (l.bytes.size() != need)
    throw FormatError("level " + std::to_string(i) + " has " + std::to_string(l.bytes.size()) + " bytes, expected " +
                      std::to_string(need));
}

}  // namespace

std::vector<Texture::Level> build_mip_chain(Texture::Level top) {
  std::vector<Texture::Level> out;
  out.push_back(std::move(top));
  while (out.back().width > 1 || out.back().height > 1) {
    const Texture::Level& s = out.back();
    Texture::Level d;
    d.width = std::max(1u, s.width / 2);
    d.height = std::max(1u, s.height / 2);
    d.rgba.resize(static_cast<size_t>(d.width) * d.height * 4);
    for (uint32_t y = 0; y < d.height; ++y)
      for (uint32_t x = 0; x < d.width; ++x) {
        uint32_t x0 = std::min(2 * x, s.width - 1), x1 = std::min(2 * x + 1, s.width - 1);
        uint32_t y0 = std::min(2 * y, s.height - 1), y1 = std::min(2 * y + 1, s.height - 1);
        for (int c = 0; c < 4; ++c) {
          auto at = [&](uint32_t xx, uint32_t yy) { return s.rgba[(static_cast<size_t>(yy) * s.width + xx) * 4 + c]; };
          unsigned sum = at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1);
          d.rgba[(static_cast<size_t>(y) * d.width + x) * 4 + c] = static_cast<uint8_t>((sum + 2) / 4);
        }
      }
    out.push_back(std::move(d));
  }
  return out;
}

Texture make_texture(scene::TextureData data, const std::string& name) {
  if (data.format != scene::PixelFormat::RGBA8)
    throw FormatError("decoder returned block-compressed data for " + name + " although RGBA8 was asked for");
  if (data.levels.empty()) throw FormatError("decoder returned no levels for " + name);
  Texture t;
  for (size_t i = 0; i < data.levels.size(); ++i) {
    uint32_t w = 0, h = 0;
    if (i > 0) {
      const Texture::Level& prev = t.levels.back();
      if (prev.width == 1 && prev.height == 1) break;  // levels past 1x1 are ignored
      w = std::max(1u, prev.width / 2);
      h = std::max(1u, prev.height / 2);
    }
    with_context(name, std::nullopt, [&] { check_level(data.levels[i], i, w, h); });
    t.levels.push_back({data.levels[i].width, data.levels[i].height, std::move(data.levels[i].bytes)});
  }
  if (t.levels.size() == 1) t.levels = build_mip_chain(std::move(t.levels.front()));
  return t;
}

Texture placeholder_texture() {
  Texture t;
  t.levels.push_back({1, 1, {255, 0, 255, 255}});
  t.placeholder = true;
  return t;
}

LX_AVX2_CLONE
glm::vec4 sample_texture(const Texture& t, glm::vec2 uv, float lod, const scene::TextureBinding& b) {
  uv = {reduce(uv.x, b.wrap_s), reduce(uv.y, b.wrap_t)};
  if (!b.mipmaps || t.levels.size() == 1 || !(lod > 0.0f)) {
    const Texture::Level& l = t.levels.front();
    return b.linear ? to_vec4(bilinear(l, uv, b)) : nearest(l, uv, b);
  }
  float max_level = static_cast<float>(t.levels.size() - 1);
  lod = std::min(lod, max_level);
  if (!b.linear) return nearest(t.levels[static_cast<size_t>(std::lround(lod))], uv, b);
  auto l0 = static_cast<size_t>(lod);
  float f = lod - static_cast<float>(l0);
  __m128 a = bilinear(t.levels[l0], uv, b);
  if (f <= 0.0f || l0 + 1 >= t.levels.size()) return to_vec4(a);
  return to_vec4(lerp4(a, bilinear(t.levels[l0 + 1], uv, b), f));
}

TextureCache::TextureCache(const scene::Scene& scene, const scene::TextureDecoder& decode,
                           const std::vector<bool>& wanted, std::vector<std::string>& warnings) {
  textures_.resize(scene.textures.size());
  std::mutex m;
  std::vector<std::string> failed;
  tbb::parallel_for(size_t(0), textures_.size(), [&](size_t i) {
    if (i >= wanted.size() || !wanted[i]) return;
    const scene::TextureHandle& h = scene.textures[i];
    std::string why;
    try {
      if (!decode) throw Error("no texture decoder was given");
      textures_[i] = make_texture(decode(h, false), h.name);
      return;
    } catch (const std::exception& e) {
      why = e.what();
    }
    textures_[i] = placeholder_texture();
    std::lock_guard lock(m);
    failed.push_back("texture '" + h.name + "': " + why + " (drawn as the placeholder)");
  });
  // Parallel decoding finishes in any order; the messages should not.
  std::sort(failed.begin(), failed.end());
  warnings.insert(warnings.end(), failed.begin(), failed.end());
}

}  // namespace lx::trace
