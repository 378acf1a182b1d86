// The little vector algebra the model view and the keyframe evaluator need.
// A NIF transform maps a point p of the child's space into the parent's as
//   p' = T + s·(R·p)
// with R applied to column vectors; composing parent ∘ child gives
//   R = Rp·Rc, s = sp·sc, T = Tp + sp·(Rp·Tc).
#pragma once

#include <cmath>

#include "formats/nif/types.h"

namespace lx::nif {

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, float k) { return {a.x * k, a.y * k, a.z * k}; }
inline Vec3 operator*(float k, Vec3 a) { return a * k; }
inline float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float length(Vec3 a) { return std::sqrt(dot(a, a)); }

inline Vec3 operator*(const Mat33& r, Vec3 p) {
  return {r.m[0][0] * p.x + r.m[0][1] * p.y + r.m[0][2] * p.z, r.m[1][0] * p.x + r.m[1][1] * p.y + r.m[1][2] * p.z,
          r.m[2][0] * p.x + r.m[2][1] * p.y + r.m[2][2] * p.z};
}
inline Mat33 operator*(const Mat33& a, const Mat33& b) {
  Mat33 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.m[r][c] = a.m[r][0] * b.m[0][c] + a.m[r][1] * b.m[1][c] + a.m[r][2] * b.m[2][c];
  return out;
}

struct Transform {
  Mat33 rotation;
  Vec3 translation;
  float scale = 1;

  Vec3 apply(Vec3 p) const { return translation + scale * (rotation * p); }
  // A direction (a normal): rotated only; the scale is uniform, so no
  // inverse-transpose is needed.
  Vec3 apply_direction(Vec3 d) const { return rotation * d; }
  // This transform applied after `child`: (this ∘ child)(p) = this(child(p)).
  Transform operator*(const Transform& child) const {
    return {rotation * child.rotation, apply(child.translation), scale * child.scale};
  }
  // Column-major 4×4 (OpenGL layout), scale folded into the rotation.
  void to_mat4(float out[16]) const {
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) out[c * 4 + r] = rotation.m[r][c] * scale;
      out[c * 4 + 3] = 0;
    }
    out[12] = translation.x;
    out[13] = translation.y;
    out[14] = translation.z;
    out[15] = 1;
  }
};

// Hamilton product; a rotation q turns v into q·v·q*.
inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Quat conjugate(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }
inline float dot(Quat a, Quat b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline Quat operator+(Quat a, Quat b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Quat operator*(Quat a, float k) { return {a.w * k, a.x * k, a.y * k, a.z * k}; }
inline Quat operator*(float k, Quat a) { return a * k; }

// The rotation matrix of a unit quaternion (column-vector convention).
inline Mat33 to_matrix(Quat q) {
  float w = q.w, x = q.x, y = q.y, z = q.z;
  Mat33 r;
  r.m[0][0] = 1 - 2 * (y * y + z * z);
  r.m[0][1] = 2 * (x * y - w * z);
  r.m[0][2] = 2 * (x * z + w * y);
  r.m[1][0] = 2 * (x * y + w * z);
  r.m[1][1] = 1 - 2 * (x * x + z * z);
  r.m[1][2] = 2 * (y * z - w * x);
  r.m[2][0] = 2 * (x * z - w * y);
  r.m[2][1] = 2 * (y * z + w * x);
  r.m[2][2] = 1 - 2 * (x * x + y * y);
  return r;
}

// A rotation of `angle` radians about a unit axis.
inline Quat axis_angle(Vec3 axis, float angle) {
  float s = std::sin(angle / 2);
  return {std::cos(angle / 2), axis.x * s, axis.y * s, axis.z * s};
}

}  // namespace lx::nif
