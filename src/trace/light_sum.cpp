#include "trace/light_sum.h"

#include <algorithm>
#include <cmath>

#include <immintrin.h>

namespace lx::trace {

namespace {

struct LightArrays {
  const float *x, *y, *z, *radius, *cut, *r, *g, *b;
};

// SSE2, on every x86-64 CPU: four lanes.
namespace sse {
using V = __m128;
constexpr int kWidth = 4;
inline V vzero() { return _mm_setzero_ps(); }
inline V vset(float f) { return _mm_set1_ps(f); }
inline V vlanes(const glm::vec3* const* v, int c) { return _mm_setr_ps((*v[0])[c], (*v[1])[c], (*v[2])[c], (*v[3])[c]); }
inline V vadd(V a, V b) { return _mm_add_ps(a, b); }
inline V vsub(V a, V b) { return _mm_sub_ps(a, b); }
inline V vmul(V a, V b) { return _mm_mul_ps(a, b); }
inline V vdiv(V a, V b) { return _mm_div_ps(a, b); }
inline V vsqrt(V a) { return _mm_sqrt_ps(a); }
inline V vmax(V a, V b) { return _mm_max_ps(a, b); }
inline V vmin(V a, V b) { return _mm_min_ps(a, b); }
inline V vlt(V a, V b) { return _mm_cmplt_ps(a, b); }
inline V vgt(V a, V b) { return _mm_cmpgt_ps(a, b); }
inline V vand(V a, V b) { return _mm_and_ps(a, b); }
inline V vandnot(V a, V b) { return _mm_andnot_ps(a, b); }
inline V vor(V a, V b) { return _mm_or_ps(a, b); }
inline void vstore(float* f, V a) { _mm_store_ps(f, a); }
#include "trace/light_sum_lanes.inc"
}  // namespace sse

// AVX, where the CPU has it (LightTable::lane_width): eight lanes. No FMA
// is enabled, so no multiply and add is fused and every lane still rounds
// as the scalar code does.
#pragma GCC push_options
#pragma GCC target("avx")
namespace avx {
using V = __m256;
constexpr int kWidth = 8;
inline V vzero() { return _mm256_setzero_ps(); }
inline V vset(float f) { return _mm256_set1_ps(f); }
inline V vlanes(const glm::vec3* const* v, int c) {
  return _mm256_setr_ps((*v[0])[c], (*v[1])[c], (*v[2])[c], (*v[3])[c], (*v[4])[c], (*v[5])[c], (*v[6])[c], (*v[7])[c]);
}
inline V vadd(V a, V b) { return _mm256_add_ps(a, b); }
inline V vsub(V a, V b) { return _mm256_sub_ps(a, b); }
inline V vmul(V a, V b) { return _mm256_mul_ps(a, b); }
inline V vdiv(V a, V b) { return _mm256_div_ps(a, b); }
inline V vsqrt(V a) { return _mm256_sqrt_ps(a); }
inline V vmax(V a, V b) { return _mm256_max_ps(a, b); }
inline V vmin(V a, V b) { return _mm256_min_ps(a, b); }
inline V vlt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
inline V vgt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
inline V vand(V a, V b) { return _mm256_and_ps(a, b); }
inline V vandnot(V a, V b) { return _mm256_andnot_ps(a, b); }
inline V vor(V a, V b) { return _mm256_or_ps(a, b); }
inline void vstore(float* f, V a) { _mm256_store_ps(f, a); }
#include "trace/light_sum_lanes.inc"
}  // namespace avx
#pragma GCC pop_options

inline __m128 gather(const float* a, const int* i) { return _mm_setr_ps(a[i[0]], a[i[1]], a[i[2]], a[i[3]]); }

template <scene::Attenuation M>
glm::vec3 sum_lights(glm::vec3 lit, std::span<const int> list, const glm::vec3& p, const glm::vec3& n,
                     const glm::vec3& diffuse, const float* X, const float* Y, const float* Z, const float* R,
                     const float* C, const float* CR, const float* CG, const float* CB) {
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z);
  const __m128 nx = _mm_set1_ps(n.x), ny = _mm_set1_ps(n.y), nz = _mm_set1_ps(n.z);
  const __m128 kx = _mm_set1_ps(diffuse.x), ky = _mm_set1_ps(diffuse.y), kz = _mm_set1_ps(diffuse.z);
  __m128 acc = _mm_setr_ps(lit.x, lit.y, lit.z, 0.0f);
  for (size_t b = 0; b < list.size(); b += 4) {
    const size_t m = std::min<size_t>(4, list.size() - b);
    // A short last block repeats its last light; those lanes are not added.
    int idx[4];
    for (size_t k = 0; k < 4; ++k) idx[k] = list[b + std::min(k, m - 1)];
    __m128 dx = _mm_sub_ps(gather(X, idx), px), dy = _mm_sub_ps(gather(Y, idx), py), dz = _mm_sub_ps(gather(Z, idx), pz);
    // d = length(to): glm's dot adds x, then y, then z.
    __m128 d = _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
    __m128 dd = _mm_max_ps(d, one);  // max(d, kMinLightDistance)
    __m128 cut = gather(C, idx);
    __m128 att = sse::attenuate<M>(gather(R, idx), cut, dd);
    __m128 c = _mm_div_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, dx), _mm_mul_ps(ny, dy)), _mm_mul_ps(nz, dz)), d);
    __m128 positive = _mm_cmpgt_ps(d, zero);
    __m128 ndotl = _mm_or_ps(_mm_and_ps(positive, _mm_max_ps(c, zero)), _mm_andnot_ps(positive, one));
    __m128 s = _mm_mul_ps(att, ndotl);
    // attenuation's cut (d >= cut gives 0), and light_term's att <= 0.
    __m128 on = _mm_and_ps(_mm_cmplt_ps(dd, cut), _mm_cmpgt_ps(att, zero));
    __m128 tr = _mm_and_ps(on, _mm_mul_ps(_mm_mul_ps(s, gather(CR, idx)), kx));
    __m128 tg = _mm_and_ps(on, _mm_mul_ps(_mm_mul_ps(s, gather(CG, idx)), ky));
    __m128 tb = _mm_and_ps(on, _mm_mul_ps(_mm_mul_ps(s, gather(CB, idx)), kz));
    // One light's (r, g, b, 0) per register, added in list order.
    __m128 t3 = zero;
    _MM_TRANSPOSE4_PS(tr, tg, tb, t3);
    acc = _mm_add_ps(acc, tr);
    if (m > 1) acc = _mm_add_ps(acc, tg);
    if (m > 2) acc = _mm_add_ps(acc, tb);
    if (m > 3) acc = _mm_add_ps(acc, t3);
  }
  alignas(16) float out[4];
  _mm_store_ps(out, acc);
  return {out[0], out[1], out[2]};
}


}  // namespace

int LightTable::lane_width() {
  static const int width = __builtin_cpu_supports("avx") ? 8 : 4;
  return width;
}

void LightTable::sum_lanes(const Lanes& q, std::span<const int> list, int width) const {
  if (list.empty()) return;
  const LightArrays L{x_.data(), y_.data(), z_.data(), radius_.data(), cut_.data(), r_.data(), g_.data(), b_.data()};
  const bool wide = width == 8 && lane_width() == 8;
  auto run = [&](auto sse, auto avx) { wide ? avx(q, 8, list, L) : sse(q, width, list, L); };
  switch (mode_) {
    case scene::Attenuation::Vanilla:
      return run(sse::sum_lanes_all<scene::Attenuation::Vanilla>, avx::sum_lanes_all<scene::Attenuation::Vanilla>);
    case scene::Attenuation::OpenMW:
      return run(sse::sum_lanes_all<scene::Attenuation::OpenMW>, avx::sum_lanes_all<scene::Attenuation::OpenMW>);
    case scene::Attenuation::Physical:
      return run(sse::sum_lanes_all<scene::Attenuation::Physical>, avx::sum_lanes_all<scene::Attenuation::Physical>);
  }
}

LightTable::LightTable(std::span<const scene::PointLight> lights, scene::Attenuation mode) : mode_(mode) {
  for (const scene::PointLight& l : lights) {
    x_.push_back(l.position.x);
    y_.push_back(l.position.y);
    z_.push_back(l.position.z);
    radius_.push_back(scene::effective_radius(l.radius));
    cut_.push_back(scene::influence_radius(mode, l.radius));
    float sign = l.flags.negative ? -1.0f : 1.0f;
    r_.push_back(sign * l.color.r);
    g_.push_back(sign * l.color.g);
    b_.push_back(sign * l.color.b);
  }
}

glm::vec3 LightTable::sum(glm::vec3 lit, std::span<const int> list, const glm::vec3& p, const glm::vec3& n,
                          const glm::vec3& diffuse) const {
  // A black (or unlit) surface gets +-0 from every light: nothing to add.
  if (list.empty() || (diffuse.x == 0.0f && diffuse.y == 0.0f && diffuse.z == 0.0f)) return lit;
  auto run = [&](auto fn) {
    return fn(lit, list, p, n, diffuse, x_.data(), y_.data(), z_.data(), radius_.data(), cut_.data(), r_.data(),
              g_.data(), b_.data());
  };
  switch (mode_) {
    case scene::Attenuation::Vanilla: return run(sum_lights<scene::Attenuation::Vanilla>);
    case scene::Attenuation::OpenMW: return run(sum_lights<scene::Attenuation::OpenMW>);
    case scene::Attenuation::Physical: return run(sum_lights<scene::Attenuation::Physical>);
  }
  return lit;
}

}  // namespace lx::trace
