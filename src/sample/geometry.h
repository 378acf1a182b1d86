// Building triangle meshes for the sample's models: boxes, cylinders,
// lathe (turned) shapes, arched slabs, displaced blobs, each appended to one
// nif::Mesh with normals and UVs (and vertex colours when the mesh has
// them). Texture coordinates are in world units divided by a texel scale,
// so that textures keep one density across a model.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "formats/nif/builder.h"
#include "formats/nif/math.h"

namespace lx::sample {

using nif::Color4;
using nif::TexCoord;
using nif::Vec3;

class MeshBuilder {
 public:
  // `colors`: every vertex gets the current colour (set_color).
  explicit MeshBuilder(bool colors = false);

  void set_color(Color4 c) { color_ = c; }
  size_t vertex_count() const { return mesh_.positions.size(); }

  // Throws lx::RefusedError past 65535 vertices (NIF indices are u16).
  uint16_t vertex(Vec3 p, Vec3 n, TexCoord uv);
  void triangle(uint16_t a, uint16_t b, uint16_t c);
  // A flat quad; corners counter-clockwise seen from the side `n` faces.
  void quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 n, TexCoord ta, TexCoord tb, TexCoord tc, TexCoord td);
  // A flat triangle, wound to face n.
  void triangle_face(Vec3 a, Vec3 b, Vec3 c, Vec3 n, TexCoord ta, TexCoord tb, TexCoord tc);

  // An axis-aligned box from lo to hi, every face projected from its axis:
  // uv = position / uv_size (v running down on the side faces).
  void box(Vec3 lo, Vec3 hi, float uv_size);
  // A box with face UVs of 0..1 on every face.
  void box_unit_uv(Vec3 lo, Vec3 hi);

  // A surface of revolution about the Z axis through (cx, cy): `profile`
  // lists (radius, z) from bottom to top; u goes round, v down the profile
  // (by arc length / uv_size). Normals are from the profile's slope.
  void lathe(float cx, float cy, const std::vector<std::pair<float, float>>& profile, int segments, float uv_size);
  // A closed cylinder (lathe with flat caps).
  void cylinder(float cx, float cy, float z0, float z1, float radius, int segments, float uv_size);

  // A slab in the XZ plane, |x| <= half_width, |y| <= half_thick, z from
  // z_spring to z_top, with a semicircular opening of `radius` centred at
  // (0, z_spring): an arch, or the head of a door. The opening's soffit and
  // the faces around it are included.
  void arch_slab(float half_width, float half_thick, float z_spring, float z_top, float radius, int segments,
                 float uv_size);

  // A sphere of radii (rx, ry, rz) about c whose surface is pushed in and out
  // by noise (amount 0..1 of the radius): rocks and tree crowns. Normals are
  // averaged from the faces.
  void blob(Vec3 c, Vec3 radii, float amount, uint32_t seed, int rings, int segments, float uv_size);

  // Appends another mesh moved by t (positions and normals), keeping its
  // UVs; colours take the current colour when the other mesh has none.
  void append(const nif::Mesh& other, const nif::Transform& t);

  nif::Mesh take() { return std::move(mesh_); }
  const nif::Mesh& mesh() const { return mesh_; }

 private:
  nif::Mesh mesh_;
  bool colors_;
  Color4 color_{1, 1, 1, 1};
};

// A rotation of `radians` about +Z (counter-clockwise seen from above) as a
// NIF transform, with a translation.
nif::Transform rotate_z(float radians, Vec3 translation = {});
nif::Transform translate(Vec3 t);

}  // namespace lx::sample
