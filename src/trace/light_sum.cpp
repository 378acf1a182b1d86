#include "trace/light_sum.h"

#include <algorithm>
#include <cmath>

#include <immintrin.h>

namespace lx::trace {

namespace {

// SSE2 (every x86-64 CPU). Each intrinsic below is one IEEE operation of
// lighting.h's scalar code, in its order, so every lane rounds as the
// scalar code does. For inputs that are not NaN, max_ps/min_ps agree with
// std::max, std::min and std::clamp as written there.
template <scene::Attenuation M>
inline __m128 attenuate(__m128 r, __m128 cut, __m128 d) {
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), three = _mm_set1_ps(3.0f);
  if constexpr (M == scene::Attenuation::Physical) {
    __m128 q = _mm_div_ps(d, cut);
    __m128 w = _mm_sub_ps(one, _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(q, q), q), q));
    w = _mm_min_ps(_mm_max_ps(w, zero), one);
    __m128 a = _mm_div_ps(r, _mm_mul_ps(three, d));
    return _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(a, a), w), w);
  } else {
    // x / 0.25 is exactly x * 4 (a power of two), at a fraction of a division's latency.
    __m128 x = _mm_mul_ps(_mm_sub_ps(_mm_div_ps(d, cut), _mm_set1_ps(0.75f)), _mm_set1_ps(4.0f));
    x = _mm_min_ps(_mm_max_ps(x, zero), one);
    __m128 base = _mm_div_ps(r, _mm_mul_ps(three, d));
    if constexpr (M == scene::Attenuation::Vanilla) {
      __m128 fade = _mm_sub_ps(one, _mm_mul_ps(x, x));
      return _mm_mul_ps(_mm_mul_ps(base, fade), fade);
    } else {
      __m128 g = _mm_sub_ps(one, _mm_mul_ps(x, x));
      __m128 f = _mm_sub_ps(one, _mm_mul_ps(g, g));
      return _mm_mul_ps(base, _mm_sub_ps(one, f));
    }
  }
}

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
    __m128 att = attenuate<M>(gather(R, idx), cut, dd);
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

template <scene::Attenuation M>
void sum_points(const LightTable::Lanes4& q, std::span<const int> list, const float* X, const float* Y, const float* Z,
                const float* R, const float* C, const float* CR, const float* CG, const float* CB) {
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  auto lanes = [](const glm::vec3* const* v, int c) { return _mm_setr_ps((*v[0])[c], (*v[1])[c], (*v[2])[c], (*v[3])[c]); };
  const __m128 px = lanes(q.p, 0), py = lanes(q.p, 1), pz = lanes(q.p, 2);
  const __m128 nx = lanes(q.n, 0), ny = lanes(q.n, 1), nz = lanes(q.n, 2);
  const __m128 kx = lanes(q.diffuse, 0), ky = lanes(q.diffuse, 1), kz = lanes(q.diffuse, 2);
  __m128 ar = lanes(q.lit, 0), ag = lanes(q.lit, 1), ab = lanes(q.lit, 2);
  // A sphere around the four points: a light whose reach misses it adds
  // +0 to every lane, so it is skipped (the grid's lists are a superset).
  glm::vec3 centre = 0.25f * (((*q.p[0] + *q.p[1]) + *q.p[2]) + *q.p[3]);
  float spread = 0.0f;
  for (int j = 0; j < 4; ++j) spread = std::max(spread, glm::length(*q.p[j] - centre));
  spread = spread * 1.001f + 1e-3f;  // rounding in the distances above
  for (int i : list) {
    glm::vec3 to(X[i] - centre.x, Y[i] - centre.y, Z[i] - centre.z);
    float reach = C[i] + spread;
    if (glm::dot(to, to) > reach * reach) continue;
    // As sum_lights, with one light for all lanes instead of one point.
    __m128 dx = _mm_sub_ps(_mm_set1_ps(X[i]), px), dy = _mm_sub_ps(_mm_set1_ps(Y[i]), py),
           dz = _mm_sub_ps(_mm_set1_ps(Z[i]), pz);
    __m128 d = _mm_sqrt_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
    __m128 dd = _mm_max_ps(d, one);
    __m128 cut = _mm_set1_ps(C[i]);
    __m128 att = attenuate<M>(_mm_set1_ps(R[i]), cut, dd);
    __m128 c = _mm_div_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, dx), _mm_mul_ps(ny, dy)), _mm_mul_ps(nz, dz)), d);
    __m128 positive = _mm_cmpgt_ps(d, zero);
    __m128 ndotl = _mm_or_ps(_mm_and_ps(positive, _mm_max_ps(c, zero)), _mm_andnot_ps(positive, one));
    __m128 s = _mm_mul_ps(att, ndotl);
    __m128 on = _mm_and_ps(_mm_cmplt_ps(dd, cut), _mm_cmpgt_ps(att, zero));
    ar = _mm_add_ps(ar, _mm_and_ps(on, _mm_mul_ps(_mm_mul_ps(s, _mm_set1_ps(CR[i])), kx)));
    ag = _mm_add_ps(ag, _mm_and_ps(on, _mm_mul_ps(_mm_mul_ps(s, _mm_set1_ps(CG[i])), ky)));
    ab = _mm_add_ps(ab, _mm_and_ps(on, _mm_mul_ps(_mm_mul_ps(s, _mm_set1_ps(CB[i])), kz)));
  }
  alignas(16) float r[4], g[4], b[4];
  _mm_store_ps(r, ar);
  _mm_store_ps(g, ag);
  _mm_store_ps(b, ab);
  for (int j = 0; j < 4; ++j) *q.lit[j] = glm::vec3(r[j], g[j], b[j]);
}

}  // namespace

void LightTable::sum4(const Lanes4& q, std::span<const int> list) const {
  if (list.empty()) return;
  auto run = [&](auto fn) {
    fn(q, list, x_.data(), y_.data(), z_.data(), radius_.data(), cut_.data(), r_.data(), g_.data(), b_.data());
  };
  switch (mode_) {
    case scene::Attenuation::Vanilla: return run(sum_points<scene::Attenuation::Vanilla>);
    case scene::Attenuation::OpenMW: return run(sum_points<scene::Attenuation::OpenMW>);
    case scene::Attenuation::Physical: return run(sum_points<scene::Attenuation::Physical>);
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
