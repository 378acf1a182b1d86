#include "formats/nif/keyframe_eval.h"

#include <algorithm>
#include <cmath>

namespace lx::nif {

namespace {

// Arithmetic on the value types, so one template interpolates them all.
float add(float a, float b) { return a + b; }
float mul(float a, float k) { return a * k; }
Vec3 add(Vec3 a, Vec3 b) { return a + b; }
Vec3 mul(Vec3 a, float k) { return a * k; }
Color4 add(Color4 a, Color4 b) { return {a.r + b.r, a.g + b.g, a.b + b.b, a.a + b.a}; }
Color4 mul(Color4 a, float k) { return {a.r * k, a.g * k, a.b * k, a.a * k}; }
template <class T>
T sub(T a, T b) {
  return add(a, mul(b, -1.0f));
}

template <class T>
T hermite(T p0, T m0, T p1, T m1, float s) {
  float s2 = s * s, s3 = s2 * s;
  float h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return add(add(mul(p0, h00), mul(m0, h10)), add(mul(p1, h01), mul(m1, h11)));
}

// The neighbours of key i, clamped at the ends, and the spacing factor
// (t_a - t_b) / (t_next - t_prev), 0 when the neighbours share a time.
struct Neighbours {
  size_t prev, next;
};
template <class K>
Neighbours neighbours(const std::vector<K>& keys, size_t i) {
  return {i == 0 ? 0 : i - 1, std::min(i + 1, keys.size() - 1)};
}
template <class K>
float spacing(const std::vector<K>& keys, Neighbours n, float from, float to) {
  float span = keys[n.next].time - keys[n.prev].time;
  return span > 0 ? (to - from) / span : 0.0f;
}

// Kochanek-Bartels tangents: `out` leaves key i towards i+1, `in` arrives
// at key i from i-1. Each is scaled by the length of its own segment over
// the two segments' mean, so unevenly spaced keys still join smoothly.
template <class T>
T tcb_out(const std::vector<Key<T>>& k, size_t i) {
  Neighbours n = neighbours(k, i);
  const TCB& p = k[i].tcb;
  T before = sub(k[i].value, k[n.prev].value), after = sub(k[n.next].value, k[i].value);
  T sum = add(mul(before, (1 - p.tension) * (1 + p.continuity) * (1 + p.bias)),
              mul(after, (1 - p.tension) * (1 - p.continuity) * (1 - p.bias)));
  return mul(sum, spacing(k, n, k[i].time, k[n.next].time));
}
template <class T>
T tcb_in(const std::vector<Key<T>>& k, size_t i) {
  Neighbours n = neighbours(k, i);
  const TCB& p = k[i].tcb;
  T before = sub(k[i].value, k[n.prev].value), after = sub(k[n.next].value, k[i].value);
  T sum = add(mul(before, (1 - p.tension) * (1 - p.continuity) * (1 + p.bias)),
              mul(after, (1 - p.tension) * (1 + p.continuity) * (1 - p.bias)));
  return mul(sum, spacing(k, n, k[n.prev].time, k[i].time));
}

// The segment holding t: keys i and i+1 with s in [0, 1), or a clamp to an
// end (seg.clamped, value of key i).
struct Segment {
  size_t i = 0;
  float s = 0;
  bool clamped = false;
};
template <class K>
Segment find_segment(const std::vector<K>& keys, float t) {
  if (keys.size() == 1 || t <= keys.front().time) return {0, 0, true};
  if (t >= keys.back().time) return {keys.size() - 1, 0, true};
  // The last key at or before t.
  auto it = std::upper_bound(keys.begin(), keys.end(), t, [](float v, const K& k) { return v < k.time; });
  size_t i = static_cast<size_t>(it - keys.begin()) - 1;
  float span = keys[i + 1].time - keys[i].time;
  return {i, span > 0 ? (t - keys[i].time) / span : 0.0f, false};
}

template <class T>
std::optional<T> evaluate_group(const KeyGroup<T>& g, float t) {
  const auto& k = g.keys;
  if (k.empty()) return std::nullopt;
  Segment seg = find_segment(k, t);
  if (seg.clamped) return k[seg.i].value;
  const Key<T>& a = k[seg.i];
  const Key<T>& b = k[seg.i + 1];
  switch (g.type) {
    case kConstantKey:
      return a.value;
    case kQuadraticKey:
      return hermite(a.value, a.out_tangent, b.value, b.in_tangent, seg.s);
    case kTcbKey:
      return hermite(a.value, tcb_out(k, seg.i), b.value, tcb_in(k, seg.i + 1), seg.s);
    case kLinearKey:
    default:
      return add(a.value, mul(sub(b.value, a.value), seg.s));
  }
}

Quat normalized(Quat q) {
  float n = std::sqrt(dot(q, q));
  return n > 0 ? q * (1 / n) : Quat{};
}

// 1/sqrt(x) near x = 0.959066 from its tangent line there, scaled by
// 1.000311 (the article's constants); good to about 1e-4 on [0.915, 1].
float rsqrt_near_one(float x) {
  constexpr float kCentre = 0.959066f, kScale = 1.000311f;
  const float at_centre = kScale / std::sqrt(kCentre);
  return at_centre * (1 - (x - kCentre) / (2 * kCentre));
}

// Renormalises a blend of two unit quaternions the cheap way: the blend's
// squared length is at least 0.5 when they are within 90°, and each extra
// step brings it back into the approximation's range.
Quat fast_normalized(Quat q) {
  float len2 = dot(q, q);
  float k = rsqrt_near_one(len2);
  if (len2 <= 0.915212f) {
    k *= rsqrt_near_one(k * k * len2);
    if (len2 <= 0.6521197f) k *= rsqrt_near_one(k * k * len2);
  }
  return q * k;
}

// A linear blend moves fastest mid-way; this cubic warp of t, t + f·t·(t−1)·
// (2t−1), slows it there by an amount fitted to the angle between the ends.
float counter_warp(float t, float cos_angle) {
  float f = 1 - 0.8227969f * cos_angle;
  f = 0.5854922f * f * f;
  return t + f * t * (t - 1) * (2 * t - 1);
}

Quat intermediate(Quat prev, Quat q, Quat next) {
  Quat inv = conjugate(q);
  Quat sum = log(inv * prev) + log(inv * next);
  return q * exp(sum * -0.25f);
}

// Squad control points of TCB quaternion key i (`out` towards i+1, `in`
// from i-1). The spacing weights here run the other way from the vector
// keys': that is what eval_rot_tcb.nif's inserted key was computed with.
Quat tcb_quat_control(const std::vector<QuatKey>& k, size_t i, bool out) {
  Neighbours n = neighbours(k, i);
  const TCB& p = k[i].tcb;
  Quat before = log(conjugate(k[n.prev].value) * k[i].value);
  Quat after = log(conjugate(k[i].value) * k[n.next].value);
  float t = 1 - p.tension;
  if (out) {
    Quat r = (before * (t * (1 + p.continuity) * (1 + p.bias)) + after * (t * (1 - p.continuity) * (1 - p.bias))) *
             spacing(k, n, k[n.prev].time, k[i].time);
    return k[i].value * exp((r + after * -1.0f) * 0.5f);
  }
  Quat r = (before * (t * (1 - p.continuity) * (1 + p.bias)) + after * (t * (1 + p.continuity) * (1 - p.bias))) *
           spacing(k, n, k[i].time, k[n.next].time);
  return k[i].value * exp((before + r * -1.0f) * 0.5f);
}

std::optional<Quat> evaluate_quats(const std::vector<QuatKey>& k, uint32_t type, float t) {
  if (k.empty()) return std::nullopt;
  Segment seg = find_segment(k, t);
  if (seg.clamped) return k[seg.i].value;
  size_t i = seg.i;
  const Quat& a = k[i].value;
  const Quat& b = k[i + 1].value;
  switch (type) {
    case kConstantKey:
      return a;
    case kQuadraticKey: {
      Neighbours na = neighbours(k, i), nb = neighbours(k, i + 1);
      return squad(a, intermediate(k[na.prev].value, a, b), intermediate(a, b, k[nb.next].value), b, seg.s);
    }
    case kTcbKey:
      return squad(a, tcb_quat_control(k, i, true), tcb_quat_control(k, i + 1, false), b, seg.s);
    case kLinearKey:
    default:
      return slerp(a, b, seg.s);
  }
}

}  // namespace

Quat log(Quat q) {
  float w = std::clamp(q.w, -1.0f, 1.0f);
  float angle = std::acos(w);
  float s = std::sin(angle);
  if (std::fabs(s) < 1e-7f) return {0, 0, 0, 0};
  float k = angle / s;
  return {0, q.x * k, q.y * k, q.z * k};
}

Quat exp(Quat v) {
  float angle = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (angle < 1e-7f) return {1, 0, 0, 0};
  float k = std::sin(angle) / angle;
  return {std::cos(angle), v.x * k, v.y * k, v.z * k};
}

Quat slerp(Quat a, Quat b, float t) {
  float c = dot(a, b);
  float w = t > 0.5f ? 1 - counter_warp(1 - t, c) : counter_warp(t, c);
  return fast_normalized(a * (1 - w) + b * w);
}

Quat slerp_exact(Quat a, Quat b, float t) {
  float c = std::clamp(dot(a, b), -1.0f, 1.0f);
  float angle = std::acos(c);
  float s = std::sin(angle);
  if (std::fabs(s) < 1e-6f) return normalized(a * (1 - t) + b * t);
  return a * (std::sin((1 - t) * angle) / s) + b * (std::sin(t * angle) / s);
}

Quat squad(Quat q0, Quat a, Quat b, Quat q1, float t) {
  return slerp(slerp(q0, q1, t), slerp(a, b, t), 2 * t * (1 - t));
}

std::optional<float> evaluate(const KeyGroup<float>& g, float t) { return evaluate_group(g, t); }
std::optional<Vec3> evaluate(const KeyGroup<Vec3>& g, float t) { return evaluate_group(g, t); }
std::optional<Color4> evaluate(const KeyGroup<Color4>& g, float t) { return evaluate_group(g, t); }

std::optional<Quat> evaluate_rotation(const NiKeyframeData& d, float t) {
  if (d.rotation_type != kXyzRotationKey) return evaluate_quats(d.rotation_keys, d.rotation_type, t);
  if (d.xyz_count == 0) return std::nullopt;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Quat q;
  bool any = false;
  for (int axis = 0; axis < 3; ++axis) {
    if (auto angle = evaluate(d.xyz_rotations[axis], t)) {
      // Each later axis is applied after (to the left of) the earlier ones.
      q = axis_angle(axes[axis], *angle) * q;
      any = true;
    }
  }
  return any ? std::optional<Quat>(q) : std::nullopt;
}

Pose evaluate(const NiKeyframeData& d, float t) {
  return {evaluate_rotation(d, t), evaluate(d.translations, t), evaluate(d.scales, t)};
}

}  // namespace lx::nif
