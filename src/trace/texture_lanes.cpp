// sample_texture for eight lanes at once with AVX2: the lanes of a
// camera-ray packet that read one texture through one binding (most of a
// packet, on most surfaces). Each lane goes through the same IEEE operations
// in the same order as sample_texture's (texture_cache.cpp), so the results
// are the same floats bit for bit; only the texel fetches (gathers) and the
// filtering (one channel of eight lanes per register, not one lane's four
// channels) are organised differently. A scalar lookup was 227 instructions
// and the tracer's largest function on the sample hall's primary rays (#13).
//
// The lanes at a level of detail at or below 0, at an integer one, or at the
// last level read one level: sample_texture filters that level alone, and
// here it is blended with weight 0 with another valid level, which gives the
// same value exactly (a * 1 + b * 0 = a for finite texels).
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "trace/texture_cache.h"
#include "trace/vec8.h"

namespace lx::trace {

namespace {

constexpr int kMaxLevels = 16;  // 16384 texels (check_level's limit) has 15

// Per level: size and first texel. The levels are separate allocations, so
// each distinct level among the lanes is gathered from its own start (most
// calls have one or two).
struct LevelTable {
  alignas(32) int32_t width[kMaxLevels];
  alignas(32) int32_t height[kMaxLevels];
  const uint8_t* data[kMaxLevels];
};

#if defined(__GNUC__) && defined(__x86_64__)
#define LX_LANES_AVX2 1

#define LX_TARGET __attribute__((target("avx2")))

LX_TARGET inline __m256 floor8(__m256 x) { return _mm256_round_ps(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }

// texture_cache.cpp's reduce(): non-finite to 0, repeat to [0, 1], clamp to [-1, 2].
LX_TARGET inline __m256 reduce8(__m256 u, bool repeat) {
  __m256 finite = _mm256_cmp_ps(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), u), _mm256_set1_ps(INFINITY), _CMP_LT_OQ);
  __m256 r = repeat ? _mm256_sub_ps(u, floor8(u))
                    : _mm256_min_ps(_mm256_max_ps(u, _mm256_set1_ps(-1.0f)), _mm256_set1_ps(2.0f));
  return _mm256_and_ps(finite, r);
}

// texture_cache.cpp's wrap() for indices in [-1, n] (repeat) or any (clamp).
LX_TARGET inline __m256i wrap8(__m256i i, __m256i n, bool repeat) {
  if (repeat) {
    __m256i r = _mm256_add_epi32(i, _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), i), n));
    __m256i over = _mm256_cmpgt_epi32(r, _mm256_sub_epi32(n, _mm256_set1_epi32(1)));  // r >= n
    return _mm256_sub_epi32(r, _mm256_and_si256(over, n));
  }
  return _mm256_min_epi32(_mm256_max_epi32(i, _mm256_setzero_si256()), _mm256_sub_epi32(n, _mm256_set1_epi32(1)));
}

// lerp4's a * (1 - t) + b * t, with 1 - t given.
LX_TARGET inline __m256 lerp8(__m256 a, __m256 b, __m256 one_minus_t, __m256 t) {
  return _mm256_add_ps(_mm256_mul_ps(a, one_minus_t), _mm256_mul_ps(b, t));
}

struct Rgba8 {
  __m256 c[4];
};

// Entry l of a 16-entry table held in two registers, per lane: two
// permutes and a blend, where gathers (microcoded on AMD's CPUs) were the
// lookup's largest cost.
LX_TARGET inline __m256i table16(__m256i lo, __m256i hi, __m256i l) {
  __m256i upper = _mm256_cmpgt_epi32(l, _mm256_set1_epi32(7));
  return _mm256_blendv_epi8(_mm256_permutevar8x32_epi32(lo, l), _mm256_permutevar8x32_epi32(hi, l), upper);
}

struct Tables {
  __m256i width[2], height[2];
};

// The four channels, as floats 0..255, of packed RGBA8 texels.
LX_TARGET inline Rgba8 unpack8(__m256i t) {
  const __m256i byte = _mm256_set1_epi32(255);
  Rgba8 r;
  r.c[0] = _mm256_cvtepi32_ps(_mm256_and_si256(t, byte));
  r.c[1] = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(t, 8), byte));
  r.c[2] = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(t, 16), byte));
  r.c[3] = _mm256_cvtepi32_ps(_mm256_srli_epi32(t, 24));
  return r;
}

LX_TARGET inline __m256i texel_bytes(__m256i row, __m256i col) { return _mm256_slli_epi32(_mm256_add_epi32(row, col), 2); }

// texture_cache.cpp's bilinear() on each lane's level `l`.
LX_TARGET inline Rgba8 bilinear8(const LevelTable& tab, const Tables& tt, __m256i l, __m256 u, __m256 v,
                                 const scene::TextureBinding& b) {
  __m256i w = table16(tt.width[0], tt.width[1], l), h = table16(tt.height[0], tt.height[1], l);

  __m256 x = _mm256_sub_ps(_mm256_mul_ps(u, _mm256_cvtepi32_ps(w)), _mm256_set1_ps(0.5f));
  __m256 y = _mm256_sub_ps(_mm256_mul_ps(v, _mm256_cvtepi32_ps(h)), _mm256_set1_ps(0.5f));
  __m256 fx0 = floor8(x), fy0 = floor8(y);
  __m256 fx = _mm256_sub_ps(x, fx0), fy = _mm256_sub_ps(y, fy0);
  __m256 gx = _mm256_sub_ps(_mm256_set1_ps(1.0f), fx), gy = _mm256_sub_ps(_mm256_set1_ps(1.0f), fy);
  __m256i x0 = _mm256_cvttps_epi32(fx0), y0 = _mm256_cvttps_epi32(fy0);
  const __m256i one = _mm256_set1_epi32(1);
  __m256i xa = wrap8(x0, w, b.wrap_s), xb = wrap8(_mm256_add_epi32(x0, one), w, b.wrap_s);
  __m256i ya = wrap8(y0, h, b.wrap_t), yb = wrap8(_mm256_add_epi32(y0, one), h, b.wrap_t);
  // Byte offsets (y * width + x) * 4 within the level: below 2^30 for
  // 16384 x 16384.
  __m256i row_a = _mm256_mullo_epi32(ya, w), row_b = _mm256_mullo_epi32(yb, w);
  __m256i at[4] = {texel_bytes(row_a, xa), texel_bytes(row_a, xb), texel_bytes(row_b, xa), texel_bytes(row_b, xb)};
  __m256i texel[4];
  alignas(32) int32_t level[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(level), l);
  __m256i todo = _mm256_set1_epi32(-1);
  for (int c = 0; c < 4; ++c) texel[c] = _mm256_setzero_si256();
  while (int left = _mm256_movemask_ps(_mm256_castsi256_ps(todo))) {
    const int first = level[__builtin_ctz(static_cast<unsigned>(left))];
    __m256i same = _mm256_and_si256(todo, _mm256_cmpeq_epi32(l, _mm256_set1_epi32(first)));
    const auto* start = reinterpret_cast<const int*>(tab.data[first]);
    for (int c = 0; c < 4; ++c) texel[c] = _mm256_mask_i32gather_epi32(texel[c], start, at[c], same, 1);
    todo = _mm256_andnot_si256(same, todo);
  }
  Rgba8 t00 = unpack8(texel[0]), t01 = unpack8(texel[1]), t10 = unpack8(texel[2]), t11 = unpack8(texel[3]);
  Rgba8 r;
  for (int c = 0; c < 4; ++c) {
    __m256 top = lerp8(t00.c[c], t01.c[c], gx, fx);
    __m256 bottom = lerp8(t10.c[c], t11.c[c], gx, fx);
    r.c[c] = lerp8(top, bottom, gy, fy);
  }
  return r;
}

LX_TARGET void lanes8(const Texture& t, const LevelTable& tab, const scene::TextureBinding& b, const glm::vec2* uv,
                      const float* lod, int n, glm::vec4* out) {
  alignas(32) float us[8], vs[8], ls[8];
  for (int k = 0; k < 8; ++k) {
    int j = k < n ? k : 0;  // spare lanes repeat lane 0
    us[k] = uv[j].x;
    vs[k] = uv[j].y;
    ls[k] = lod[j];
  }
  __m256 u = reduce8(_mm256_load_ps(us), b.wrap_s), v = reduce8(_mm256_load_ps(vs), b.wrap_t);
  const int levels = static_cast<int>(t.levels.size());
  __m256i l0 = _mm256_setzero_si256(), l1 = l0;
  __m256 f = _mm256_setzero_ps();
  if (b.mipmaps && levels > 1) {
    __m256 lodv = _mm256_load_ps(ls);
    __m256 positive = _mm256_cmp_ps(lodv, _mm256_setzero_ps(), _CMP_GT_OQ);
    __m256 lc = _mm256_min_ps(lodv, _mm256_set1_ps(static_cast<float>(levels - 1)));
    __m256i li = _mm256_and_si256(_mm256_cvttps_epi32(lc), _mm256_castps_si256(positive));
    __m256 fr = _mm256_sub_ps(lc, _mm256_cvtepi32_ps(li));
    const __m256i last = _mm256_set1_epi32(levels - 1);
    __m256i has_next = _mm256_cmpgt_epi32(last, li);  // l0 + 1 < levels
    __m256 blend = _mm256_and_ps(_mm256_and_ps(positive, _mm256_castsi256_ps(has_next)),
                                 _mm256_cmp_ps(fr, _mm256_setzero_ps(), _CMP_GT_OQ));
    l0 = li;
    l1 = _mm256_min_epi32(_mm256_add_epi32(li, _mm256_set1_epi32(1)), last);
    f = _mm256_and_ps(blend, fr);
  }
  Tables tt;
  for (int i = 0; i < 2; ++i) {
    tt.width[i] = _mm256_load_si256(reinterpret_cast<const __m256i*>(tab.width + 8 * i));
    tt.height[i] = _mm256_load_si256(reinterpret_cast<const __m256i*>(tab.height + 8 * i));
  }
  Rgba8 a = bilinear8(tab, tt, l0, u, v, b);
  alignas(32) float ch[4][8];
  if (_mm256_movemask_ps(_mm256_cmp_ps(f, _mm256_setzero_ps(), _CMP_NEQ_UQ)) == 0) {
    // No lane blends two levels (magnified, or at integer levels): the
    // blend with weight 0 would give `a` exactly, so it is skipped.
    for (int i = 0; i < 4; ++i) _mm256_store_ps(ch[i], _mm256_mul_ps(a.c[i], _mm256_set1_ps(1.0f / 255.0f)));
  } else {
    Rgba8 c = bilinear8(tab, tt, l1, u, v, b);
    __m256 g = _mm256_sub_ps(_mm256_set1_ps(1.0f), f);
    for (int i = 0; i < 4; ++i)
      _mm256_store_ps(ch[i], _mm256_mul_ps(lerp8(a.c[i], c.c[i], g, f), _mm256_set1_ps(1.0f / 255.0f)));
  }
  for (int k = 0; k < n; ++k) out[k] = glm::vec4(ch[0][k], ch[1][k], ch[2][k], ch[3][k]);
}

#undef LX_TARGET
#endif

}  // namespace

void sample_texture_lanes(const Texture& t, const scene::TextureBinding& b, const glm::vec2* uv, const float* lod,
                          int n, glm::vec4* out) {
#ifdef LX_LANES_AVX2
  const bool avx2 = vec8::cpu_has_avx2();
  const int levels = static_cast<int>(t.levels.size());
  LevelTable tab{};  // entries past the last level are never selected
  if (avx2 && b.linear && levels > 0 && levels <= kMaxLevels) {
    for (int i = 0; i < levels; ++i) {
      const Texture::Level& l = t.levels[static_cast<size_t>(i)];
      tab.width[i] = static_cast<int32_t>(l.width);
      tab.height[i] = static_cast<int32_t>(l.height);
      tab.data[i] = l.rgba.data();
    }
    for (int k = 0; k < n; k += 8) lanes8(t, tab, b, uv + k, lod + k, std::min(8, n - k), out + k);
    return;
  }
#endif
  for (int k = 0; k < n; ++k) out[k] = sample_texture(t, uv[k], lod[k], b);
}

}  // namespace lx::trace
