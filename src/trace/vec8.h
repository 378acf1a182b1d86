// Eight float lanes in AVX2 registers, for code that keeps a camera packet's
// values one component per register (packet_lanes.cpp). Each helper is one
// IEEE operation per lane, or a composition in glm's order, so that a lane
// computes what glm computes on one value:
//
//   lerp:        (v0 * b0 + v1 * b1) + v2 * b2            (TrianglePoint::lerp)
//   mat4 * vec4: (m0 * x + m1 * y) + (m2 * z + m3), w = 1 (m3 * 1 is m3)
//   mat3 * vec3: (m0 * x + m1 * y) + m2 * z
//   dot:         (x * x' + y * y') + z * z'
//
// The functions carry target("avx2"): callers check the CPU first. FMA is
// not enabled, so no multiply and add is fused.
#pragma once

#if defined(__GNUC__) && defined(__x86_64__)
#define LX_VEC8 1

#include <immintrin.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#define LX_VEC8_TARGET __attribute__((target("avx2")))

namespace lx::trace::vec8 {

// Whether this CPU runs the helpers below; asked once.
inline bool cpu_has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

using F = __m256;
struct V3 {
  F x, y, z;
};
struct V4 {
  F x, y, z, w;
};

LX_VEC8_TARGET inline F add(F a, F b) { return _mm256_add_ps(a, b); }
LX_VEC8_TARGET inline F sub(F a, F b) { return _mm256_sub_ps(a, b); }
LX_VEC8_TARGET inline F mul(F a, F b) { return _mm256_mul_ps(a, b); }
LX_VEC8_TARGET inline F bc(float f) { return _mm256_set1_ps(f); }
LX_VEC8_TARGET inline F neg(F a) { return _mm256_xor_ps(a, _mm256_set1_ps(-0.0f)); }
LX_VEC8_TARGET inline F pick(F mask, F yes, F no) { return _mm256_blendv_ps(no, yes, mask); }
// std::max(a, b) and glm::max: a < b ? b : a. max_ps(x, y) is x > y ? x : y.
LX_VEC8_TARGET inline F std_max(F a, F b) { return _mm256_max_ps(b, a); }
// glm::min(a, b): b < a ? b : a. min_ps(x, y) is x < y ? x : y.
LX_VEC8_TARGET inline F glm_min(F a, F b) { return _mm256_min_ps(b, a); }

LX_VEC8_TARGET inline V3 add3(const V3& a, const V3& b) { return {add(a.x, b.x), add(a.y, b.y), add(a.z, b.z)}; }
LX_VEC8_TARGET inline V3 sub3(const V3& a, const V3& b) { return {sub(a.x, b.x), sub(a.y, b.y), sub(a.z, b.z)}; }
LX_VEC8_TARGET inline V3 mul3(const V3& a, const V3& b) { return {mul(a.x, b.x), mul(a.y, b.y), mul(a.z, b.z)}; }
LX_VEC8_TARGET inline V3 scale(const V3& v, F s) { return {mul(v.x, s), mul(v.y, s), mul(v.z, s)}; }
LX_VEC8_TARGET inline V3 neg3(const V3& v) { return {neg(v.x), neg(v.y), neg(v.z)}; }
LX_VEC8_TARGET inline V3 bc3(const glm::vec3& v) { return {bc(v.x), bc(v.y), bc(v.z)}; }
LX_VEC8_TARGET inline V3 pick3(F mask, const V3& yes, const V3& no) {
  return {pick(mask, yes.x, no.x), pick(mask, yes.y, no.y), pick(mask, yes.z, no.z)};
}
LX_VEC8_TARGET inline F dot(const V3& a, const V3& b) { return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z)); }
LX_VEC8_TARGET inline V3 cross(const V3& x, const V3& y) {  // glm::cross
  return {sub(mul(x.y, y.z), mul(y.y, x.z)), sub(mul(x.z, y.x), mul(y.z, x.x)), sub(mul(x.x, y.y), mul(y.x, x.y))};
}
LX_VEC8_TARGET inline F lerp(F a, F b, F c, const F w[3]) { return add(add(mul(a, w[0]), mul(b, w[1])), mul(c, w[2])); }
LX_VEC8_TARGET inline V3 lerp3(const V3& a, const V3& b, const V3& c, const F w[3]) {
  return {lerp(a.x, b.x, c.x, w), lerp(a.y, b.y, c.y, w), lerp(a.z, b.z, c.z, w)};
}
LX_VEC8_TARGET inline F mat3_row(const glm::mat3& m, const V3& v, int c) {
  return add(add(mul(bc(m[0][c]), v.x), mul(bc(m[1][c]), v.y)), mul(bc(m[2][c]), v.z));
}
LX_VEC8_TARGET inline V3 times(const glm::mat3& m, const V3& v) {
  return {mat3_row(m, v, 0), mat3_row(m, v, 1), mat3_row(m, v, 2)};
}
LX_VEC8_TARGET inline F point_row(const glm::mat4& m, const V3& p, int c) {
  return add(add(mul(bc(m[0][c]), p.x), mul(bc(m[1][c]), p.y)), add(mul(bc(m[2][c]), p.z), bc(m[3][c])));
}
LX_VEC8_TARGET inline V3 transform_point(const glm::mat4& m, const V3& p) {  // vec3(m * vec4(p, 1))
  return {point_row(m, p, 0), point_row(m, p, 1), point_row(m, p, 2)};
}

// Eight lanes' rows of four floats as four vectors of eight.
LX_VEC8_TARGET inline V4 transpose(const __m128* r) {
  const F a = _mm256_insertf128_ps(_mm256_castps128_ps256(r[0]), r[4], 1);
  const F b = _mm256_insertf128_ps(_mm256_castps128_ps256(r[1]), r[5], 1);
  const F c = _mm256_insertf128_ps(_mm256_castps128_ps256(r[2]), r[6], 1);
  const F d = _mm256_insertf128_ps(_mm256_castps128_ps256(r[3]), r[7], 1);
  const F t0 = _mm256_unpacklo_ps(a, b), t1 = _mm256_unpackhi_ps(a, b);
  const F t2 = _mm256_unpacklo_ps(c, d), t3 = _mm256_unpackhi_ps(c, d);
  return {_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)),
          _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2))};
}
// Four vectors of eight lanes as each lane's row of four.
LX_VEC8_TARGET inline void transpose_back(const V4& a, __m128* row) {
  const F t0 = _mm256_unpacklo_ps(a.x, a.y), t1 = _mm256_unpackhi_ps(a.x, a.y);
  const F t2 = _mm256_unpacklo_ps(a.z, a.w), t3 = _mm256_unpackhi_ps(a.z, a.w);
  const F u[4] = {_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)),
                  _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2))};
  for (int j = 0; j < 4; ++j) {
    row[j] = _mm256_castps256_ps128(u[j]);
    row[j + 4] = _mm256_extractf128_ps(u[j], 1);
  }
}
LX_VEC8_TARGET inline V3 xyz(const V4& v) { return {v.x, v.y, v.z}; }
// Eight rows of eight floats as eight columns (col[c] holds row j's float c
// in lane j).
LX_VEC8_TARGET inline void transpose8(const F* row, F* col) {
  F t[8], u[8];
  for (int i = 0; i < 4; ++i) {
    t[2 * i] = _mm256_unpacklo_ps(row[2 * i], row[2 * i + 1]);
    t[2 * i + 1] = _mm256_unpackhi_ps(row[2 * i], row[2 * i + 1]);
  }
  for (int h = 0; h < 2; ++h) {  // rows 0-3, then 4-7
    u[4 * h + 0] = _mm256_shuffle_ps(t[4 * h], t[4 * h + 2], _MM_SHUFFLE(1, 0, 1, 0));
    u[4 * h + 1] = _mm256_shuffle_ps(t[4 * h], t[4 * h + 2], _MM_SHUFFLE(3, 2, 3, 2));
    u[4 * h + 2] = _mm256_shuffle_ps(t[4 * h + 1], t[4 * h + 3], _MM_SHUFFLE(1, 0, 1, 0));
    u[4 * h + 3] = _mm256_shuffle_ps(t[4 * h + 1], t[4 * h + 3], _MM_SHUFFLE(3, 2, 3, 2));
  }
  // u[c] holds float c of rows 0-3 in its low half and float c + 4 in its
  // high half, u[c + 4] the same of rows 4-7.
  for (int c = 0; c < 4; ++c) {
    col[c] = _mm256_permute2f128_ps(u[c], u[c + 4], 0x20);
    col[c + 4] = _mm256_permute2f128_ps(u[c], u[c + 4], 0x31);
  }
}

// Element i of an array of vec3 as four floats: the fourth is the next
// element's first, or 0 for the last (never read past the array's end).
LX_VEC8_TARGET inline __m128 load3(const glm::vec3* v, uint32_t i, size_t n) {
  const float* f = &v[i].x;
  return i + 1 < n ? _mm_loadu_ps(f) : _mm_setr_ps(f[0], f[1], f[2], 0.0f);
}
LX_VEC8_TARGET inline __m128 load2(const glm::vec2* v, uint32_t i) {
  return _mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(&v[i].x)));
}
LX_VEC8_TARGET inline __m128 load4(const glm::vec4* v, uint32_t i) { return _mm_loadu_ps(&v[i].x); }

// Eight lanes' elements index[j] of an array, transposed; Load(i) gives one
// element as four floats.
template <class Load>
LX_VEC8_TARGET inline V4 gather_rows(const uint32_t* index, Load load) {
  __m128 r[8];
  for (int j = 0; j < 8; ++j) r[j] = load(index[j]);
  return transpose(r);
}

// surface.h's lod_log2 on eight lanes, the same floats: the polynomial on
// normal floats, std::log2 for the rest (zero, denormals, infinities, NaN).
LX_VEC8_TARGET inline F lod_log2(F x) {
  const F normal = _mm256_and_ps(_mm256_cmp_ps(x, bc(1.17549435e-38f), _CMP_GE_OQ),
                                 _mm256_cmp_ps(x, bc(3.40282347e38f), _CMP_LE_OQ));
  const __m256i bits = _mm256_castps_si256(x);
  const F e = _mm256_cvtepi32_ps(_mm256_sub_epi32(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(127)));
  const F m = _mm256_castsi256_ps(
      _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)), _mm256_set1_epi32(0x3f800000)));
  const F t = sub(m, bc(1.0f));
  F p = bc(0.045265503f);
  p = sub(mul(p, t), bc(0.19351040f));
  p = add(mul(p, t), bc(0.41524097f));
  p = sub(mul(p, t), bc(0.70886385f));
  p = add(mul(p, t), bc(1.4418797f));
  F r = add(e, mul(p, t));
  if (const int odd = ~_mm256_movemask_ps(normal) & 0xff) {
    alignas(32) float rs[8], xs[8];
    _mm256_store_ps(rs, r);
    _mm256_store_ps(xs, x);
    for (int j = 0; j < 8; ++j)
      if (odd >> j & 1) rs[j] = std::log2(xs[j]);
    r = _mm256_load_ps(rs);
  }
  return r;
}

}  // namespace lx::trace::vec8

#endif
