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
inline V vload(const float* f) { return _mm_loadu_ps(f); }
inline void vstoreu(float* f, V a) { _mm_storeu_ps(f, a); }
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
inline V vload(const float* f) { return _mm256_loadu_ps(f); }
inline void vstoreu(float* f, V a) { _mm256_storeu_ps(f, a); }
#include "trace/light_sum_lanes.inc"
}  // namespace avx
#pragma GCC pop_options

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
    case scene::Attenuation::InverseSquare:
      return run(sse::sum_lanes_all<scene::Attenuation::InverseSquare>,
                 avx::sum_lanes_all<scene::Attenuation::InverseSquare>);
  }
}

void LightTable::sum_arrays(const Arrays& q, std::span<const int> list) const {
  if (list.empty()) return;
  const LightArrays L{x_.data(), y_.data(), z_.data(), radius_.data(), cut_.data(), r_.data(), g_.data(), b_.data()};
  auto run = [&](auto sse, auto avx) { lane_width() == 8 ? avx(q, list, L) : sse(q, list, L); };
  using scene::Attenuation;
  switch (mode_) {
    case Attenuation::Vanilla:
      return run(sse::sum_arrays_all<Attenuation::Vanilla>, avx::sum_arrays_all<Attenuation::Vanilla>);
    case Attenuation::OpenMW:
      return run(sse::sum_arrays_all<Attenuation::OpenMW>, avx::sum_arrays_all<Attenuation::OpenMW>);
    case Attenuation::Physical:
      return run(sse::sum_arrays_all<Attenuation::Physical>, avx::sum_arrays_all<Attenuation::Physical>);
    case Attenuation::InverseSquare:
      return run(sse::sum_arrays_all<Attenuation::InverseSquare>, avx::sum_arrays_all<Attenuation::InverseSquare>);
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
  // One point in all four lanes of the lane kernel: the same operations, so
  // the same bits, as one lane of a packet. This path serves the lanes a
  // packet cannot take (layers, overlays, culled faces) and bounce
  // vertices, so the three idle lanes cost little overall.
  glm::vec3 spare[3] = {lit, lit, lit};
  Lanes q;
  for (int j = 0; j < 4; ++j) {
    q.p[j] = &p;
    q.n[j] = &n;
    q.diffuse[j] = &diffuse;
    q.lit[j] = j == 0 ? &lit : &spare[j - 1];
  }
  sum_lanes(q, list, 4);
  return lit;
}

}  // namespace lx::trace
