// The per-light step of LightTable::sum_lanes, for one vector width.
// light_sum.cpp includes this once per width, inside a namespace that
// defines V (the vector type), kWidth, and the operations used below as
// thin wrappers of the SSE or AVX intrinsics. Each operation is one IEEE
// operation of lighting.h's scalar code, in its order, so every lane rounds
// as the scalar code does; for inputs that are not NaN, vmax/vmin agree
// with std::max, std::min and std::clamp as written there.

template <scene::Attenuation M>
inline V attenuate(V r, V cut, V d) {
  const V zero = vzero(), one = vset(1.0f), three = vset(3.0f);
  if constexpr (M == scene::Attenuation::Physical) {
    V q = vdiv(d, cut);
    V w = vsub(one, vmul(vmul(vmul(q, q), q), q));
    w = vmin(vmax(w, zero), one);
    V a = vdiv(r, vmul(three, d));
    return vmul(vmul(vmul(a, a), w), w);
  } else if constexpr (M == scene::Attenuation::InverseSquare) {
    V a = vdiv(r, vmul(three, d));  // cut by the caller's d < cut mask
    return vmul(a, a);
  } else {
    // x / 0.25 is exactly x * 4 (a power of two), at a fraction of a division's latency.
    V x = vmul(vsub(vdiv(d, cut), vset(0.75f)), vset(4.0f));
    x = vmin(vmax(x, zero), one);
    V base = vdiv(r, vmul(three, d));
    if constexpr (M == scene::Attenuation::Vanilla) {
      V fade = vsub(one, vmul(x, x));
      return vmul(vmul(base, fade), fade);
    } else {
      V g = vsub(one, vmul(x, x));
      V f = vsub(one, vmul(g, g));
      return vmul(base, vsub(one, f));
    }
  }
}

// kWidth lanes of q from `first`, over every light of the list.
template <scene::Attenuation M>
void sum_lanes(const LightTable::Lanes& q, int first, std::span<const int> list, const LightArrays& L) {
  const V zero = vzero(), one = vset(1.0f);
  const glm::vec3* const* P = q.p + first;
  const V px = vlanes(P, 0), py = vlanes(P, 1), pz = vlanes(P, 2);
  const V nx = vlanes(q.n + first, 0), ny = vlanes(q.n + first, 1), nz = vlanes(q.n + first, 2);
  const V kx = vlanes(q.diffuse + first, 0), ky = vlanes(q.diffuse + first, 1), kz = vlanes(q.diffuse + first, 2);
  V ar = vlanes(q.lit + first, 0), ag = vlanes(q.lit + first, 1), ab = vlanes(q.lit + first, 2);
  // A sphere around the lanes' points: a light whose reach misses it adds
  // +0 to every lane, so it is skipped (the grid's lists are a superset).
  glm::vec3 centre(0.0f);
  for (int j = 0; j < kWidth; ++j) centre += *P[j];
  centre *= 1.0f / kWidth;
  // The largest distance as the root of the largest square: one root, the
  // same float (sqrt is correctly rounded and never decreasing).
  float spread2 = 0.0f;
  for (int j = 0; j < kWidth; ++j) {
    glm::vec3 e = *P[j] - centre;
    spread2 = std::max(spread2, glm::dot(e, e));
  }
  float spread = std::sqrt(spread2) * 1.001f + 1e-3f;  // rounding in the distances above
  for (int i : list) {
    glm::vec3 to(L.x[i] - centre.x, L.y[i] - centre.y, L.z[i] - centre.z);
    float reach = L.cut[i] + spread;
    if (glm::dot(to, to) > reach * reach) continue;
    // light_term: to = light - p, d = length(to) (glm's dot adds x, then y, then z).
    V dx = vsub(vset(L.x[i]), px), dy = vsub(vset(L.y[i]), py), dz = vsub(vset(L.z[i]), pz);
    V d = vsqrt(vadd(vadd(vmul(dx, dx), vmul(dy, dy)), vmul(dz, dz)));
    V dd = vmax(d, one);  // max(d, kMinLightDistance)
    V cut = vset(L.cut[i]);
    V att = attenuate<M>(vset(L.radius[i]), cut, dd);
    V c = vdiv(vadd(vadd(vmul(nx, dx), vmul(ny, dy)), vmul(nz, dz)), d);
    V positive = vgt(d, zero);
    V ndotl = vor(vand(positive, vmax(c, zero)), vandnot(positive, one));
    V s = vmul(att, ndotl);
    // attenuation's cut (d >= cut gives 0), and light_term's att <= 0.
    V on = vand(vlt(dd, cut), vgt(att, zero));
    ar = vadd(ar, vand(on, vmul(vmul(s, vset(L.r[i])), kx)));
    ag = vadd(ag, vand(on, vmul(vmul(s, vset(L.g[i])), ky)));
    ab = vadd(ab, vand(on, vmul(vmul(s, vset(L.b[i])), kz)));
  }
  alignas(32) float r[kWidth], g[kWidth], b[kWidth];
  vstore(r, ar);
  vstore(g, ag);
  vstore(b, ab);
  for (int j = 0; j < kWidth; ++j) *q.lit[first + j] = glm::vec3(r[j], g[j], b[j]);
}

template <scene::Attenuation M>
void sum_lanes_all(const LightTable::Lanes& q, int lanes, std::span<const int> list, const LightArrays& L) {
  for (int first = 0; first + kWidth <= lanes; first += kWidth) sum_lanes<M>(q, first, list, L);
}
