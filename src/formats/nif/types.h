// The value types of NIF 4.0.0.2 fields, laid out exactly as they are on
// disk (little-endian floats and integers, no padding) so that arrays of
// them are read and written with one copy. No rendering API types here:
// renderers convert from these plain structs.
#pragma once

#include <cstdint>
#include <type_traits>

namespace lx::nif {

struct TexCoord {
  float u = 0, v = 0;
};
struct Vec3 {
  float x = 0, y = 0, z = 0;
};
struct Vec4 {
  float x = 0, y = 0, z = 0, w = 0;
};
struct Color3 {
  float r = 0, g = 0, b = 0;
};
struct Color4 {
  float r = 0, g = 0, b = 0, a = 0;
};
// Stored w first, then x, y, z.
struct Quat {
  float w = 1, x = 0, y = 0, z = 0;
};
// Row-major: m[r][c] is the file's float 3r + c; applied to column vectors.
struct Mat33 {
  float m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};
// m11, m21, m12, m22 in file order.
struct Mat22 {
  float m[4] = {1, 0, 0, 1};
};
struct Triangle {
  uint16_t a = 0, b = 0, c = 0;
};
struct Bound {
  Vec3 center;
  float radius = 0;
};
struct Plane {
  Vec3 normal;
  float constant = 0;
};
struct ByteColor4 {
  uint8_t r = 0, g = 0, b = 0, a = 0;
};
// Tension, continuity, bias: the order they are stored in (checked against
// eval_pos_tcb.nif, whose inserted key only matches in this order).
struct TCB {
  float tension = 0, continuity = 0, bias = 0;
};

// A bone's influence on one vertex: 6 bytes on disk, hence packed.
struct [[gnu::packed]] VertexWeight {
  uint16_t vertex = 0;
  float weight = 0;
};

template <class T>
inline constexpr bool kDiskPod = std::is_trivially_copyable_v<T>;

static_assert(sizeof(TexCoord) == 8 && sizeof(Vec3) == 12 && sizeof(Vec4) == 16 && sizeof(Color3) == 12 &&
              sizeof(Color4) == 16 && sizeof(Quat) == 16 && sizeof(Mat33) == 36 && sizeof(Mat22) == 16 &&
              sizeof(Triangle) == 6 && sizeof(Bound) == 16 && sizeof(Plane) == 16 && sizeof(ByteColor4) == 4 &&
              sizeof(TCB) == 12 && sizeof(VertexWeight) == 6,
              "NIF value types must match their on-disk sizes");

}  // namespace lx::nif
