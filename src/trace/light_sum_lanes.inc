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

// Every light of the list added to the lanes' sums (ar, ag, ab), at points
// p with normals n and diffuse colours k. A light whose reach misses the
// sphere (centre, spread) around the points adds +0 to every lane, so it is
// skipped (the grid's lists are a superset).
template <scene::Attenuation M>
inline void add_lights(V px, V py, V pz, V nx, V ny, V nz, V kx, V ky, V kz, V& ar, V& ag, V& ab,
                       const glm::vec3& centre, float spread, std::span<const int> list, const LightArrays& L) {
  const V zero = vzero(), one = vset(1.0f);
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
}

// The sphere's spread from its centre: the largest distance, as the root of
// the largest square (one root, the same float: sqrt is correctly rounded and
// never decreasing), with a margin for rounding in the distances.
inline float spread_of(const glm::vec3* p, const glm::vec3& centre) {
  float spread2 = 0.0f;
  for (int j = 0; j < kWidth; ++j) {
    glm::vec3 e = p[j] - centre;
    spread2 = std::max(spread2, glm::dot(e, e));
  }
  return std::sqrt(spread2) * 1.001f + 1e-3f;
}

// kWidth lanes of q from `first`, over every light of the list.
template <scene::Attenuation M>
void sum_lanes(const LightTable::Lanes& q, int first, std::span<const int> list, const LightArrays& L) {
  const glm::vec3* const* P = q.p + first;
  const V px = vlanes(P, 0), py = vlanes(P, 1), pz = vlanes(P, 2);
  const V nx = vlanes(q.n + first, 0), ny = vlanes(q.n + first, 1), nz = vlanes(q.n + first, 2);
  const V kx = vlanes(q.diffuse + first, 0), ky = vlanes(q.diffuse + first, 1), kz = vlanes(q.diffuse + first, 2);
  V ar = vlanes(q.lit + first, 0), ag = vlanes(q.lit + first, 1), ab = vlanes(q.lit + first, 2);
  glm::vec3 p[kWidth], centre(0.0f);
  for (int j = 0; j < kWidth; ++j) {
    p[j] = *P[j];
    centre += p[j];
  }
  centre *= 1.0f / kWidth;
  add_lights<M>(px, py, pz, nx, ny, nz, kx, ky, kz, ar, ag, ab, centre, spread_of(p, centre), list, L);
  alignas(32) float r[kWidth], g[kWidth], b[kWidth];
  vstore(r, ar);
  vstore(g, ag);
  vstore(b, ab);
  for (int j = 0; j < kWidth; ++j) *q.lit[first + j] = glm::vec3(r[j], g[j], b[j]);
}

// The same for the array form, kWidth lanes from `first`.
template <scene::Attenuation M>
void sum_arrays(const LightTable::Arrays& q, int first, std::span<const int> list, const LightArrays& L) {
  const V px = vload(q.px + first), py = vload(q.py + first), pz = vload(q.pz + first);
  V ar = vload(q.r + first), ag = vload(q.g + first), ab = vload(q.b + first);
  glm::vec3 p[kWidth], centre(0.0f);
  for (int j = 0; j < kWidth; ++j) {
    p[j] = glm::vec3(q.px[first + j], q.py[first + j], q.pz[first + j]);
    centre += p[j];
  }
  centre *= 1.0f / kWidth;
  add_lights<M>(px, py, pz, vload(q.nx + first), vload(q.ny + first), vload(q.nz + first), vload(q.kx + first),
                vload(q.ky + first), vload(q.kz + first), ar, ag, ab, centre, spread_of(p, centre), list, L);
  vstoreu(q.r + first, ar);
  vstoreu(q.g + first, ag);
  vstoreu(q.b + first, ab);
}

template <scene::Attenuation M>
void sum_arrays_all(const LightTable::Arrays& q, std::span<const int> list, const LightArrays& L) {
  for (int first = 0; first + kWidth <= LightTable::kMaxLanes; first += kWidth) sum_arrays<M>(q, first, list, L);
}

template <scene::Attenuation M>
void sum_lanes_all(const LightTable::Lanes& q, int lanes, std::span<const int> list, const LightArrays& L) {
  for (int first = 0; first + kWidth <= lanes; first += kWidth) sum_lanes<M>(q, first, list, L);
}
