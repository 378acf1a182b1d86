#include "sample/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "sample/noise.h"

namespace lx::sample {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

Vec3 normalize(Vec3 v) {
  float l = nif::length(v);
  return l > 0 ? v * (1 / l) : Vec3{0, 0, 1};
}

// The axes of a box face: outward normal, u along the face, v up the face,
// with u x v = normal, so corners (-u-v, +u-v, +u+v, -u+v) run counter-
// clockwise seen from outside.
struct FaceAxes {
  Vec3 n, u, v;
};
constexpr FaceAxes kBoxFaces[6] = {
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}},
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}},
};

// World-projected texture coordinates on a face: v runs down, as images do.
TexCoord project(Vec3 p, const FaceAxes& f, float uv_size) {
  return {nif::dot(p, f.u) / uv_size, -nif::dot(p, f.v) / uv_size};
}

}  // namespace

MeshBuilder::MeshBuilder(bool colors) : colors_(colors) { mesh_.uv_sets.resize(1); }

uint16_t MeshBuilder::vertex(Vec3 p, Vec3 n, TexCoord uv) {
  if (mesh_.positions.size() >= 0xFFFF) throw RefusedError("sample mesh: more than 65535 vertices");
  mesh_.positions.push_back(p);
  mesh_.normals.push_back(normalize(n));
  mesh_.uv_sets[0].push_back(uv);
  if (colors_) mesh_.colors.push_back(color_);
  return static_cast<uint16_t>(mesh_.positions.size() - 1);
}

void MeshBuilder::triangle(uint16_t a, uint16_t b, uint16_t c) { mesh_.triangles.push_back({a, b, c}); }

void MeshBuilder::quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 n, TexCoord ta, TexCoord tb, TexCoord tc, TexCoord td) {
  uint16_t ia = vertex(a, n, ta), ib = vertex(b, n, tb), ic = vertex(c, n, tc), id = vertex(d, n, td);
  // The diagonals' cross product is the quad's area normal even when one of
  // its triangles is degenerate; wind the quad so that it faces n.
  if (nif::dot(nif::cross(c - a, d - b), n) >= 0) {
    triangle(ia, ib, ic);
    triangle(ia, ic, id);
  } else {
    triangle(ia, ic, ib);
    triangle(ia, id, ic);
  }
}

void MeshBuilder::triangle_face(Vec3 a, Vec3 b, Vec3 c, Vec3 n, TexCoord ta, TexCoord tb, TexCoord tc) {
  uint16_t ia = vertex(a, n, ta), ib = vertex(b, n, tb), ic = vertex(c, n, tc);
  if (nif::dot(nif::cross(b - a, c - a), n) >= 0)
    triangle(ia, ib, ic);
  else
    triangle(ia, ic, ib);
}

void MeshBuilder::box(Vec3 lo, Vec3 hi, float uv_size) {
  Vec3 c = (lo + hi) * 0.5f, h = (hi - lo) * 0.5f;
  for (const FaceAxes& f : kBoxFaces) {
    auto corner = [&](float su, float sv) {
      Vec3 d = f.n + f.u * su + f.v * sv;
      return Vec3{c.x + d.x * h.x, c.y + d.y * h.y, c.z + d.z * h.z};
    };
    Vec3 p[4] = {corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)};
    quad(p[0], p[1], p[2], p[3], f.n, project(p[0], f, uv_size), project(p[1], f, uv_size), project(p[2], f, uv_size),
         project(p[3], f, uv_size));
  }
}

void MeshBuilder::box_unit_uv(Vec3 lo, Vec3 hi) {
  Vec3 c = (lo + hi) * 0.5f, h = (hi - lo) * 0.5f;
  for (const FaceAxes& f : kBoxFaces) {
    auto corner = [&](float su, float sv) {
      Vec3 d = f.n + f.u * su + f.v * sv;
      return Vec3{c.x + d.x * h.x, c.y + d.y * h.y, c.z + d.z * h.z};
    };
    quad(corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1), f.n, {0, 1}, {1, 1}, {1, 0}, {0, 0});
  }
}

void MeshBuilder::lathe(float cx, float cy, const std::vector<std::pair<float, float>>& profile, int segments,
                        float uv_size) {
  if (profile.size() < 2 || segments < 3) return;
  // Normals in the (r, z) plane, one per profile edge; a vertex takes the
  // average of its two edges unless they meet at a crease (> 40 degrees),
  // where each edge keeps its own.
  size_t edges = profile.size() - 1;
  std::vector<std::pair<float, float>> en(edges);
  std::vector<float> arc(profile.size(), 0);
  float rmax = 0;
  for (size_t e = 0; e < edges; ++e) {
    float dr = profile[e + 1].first - profile[e].first, dz = profile[e + 1].second - profile[e].second;
    float l = std::sqrt(dr * dr + dz * dz);
    en[e] = l > 0 ? std::pair{dz / l, -dr / l} : std::pair{1.0f, 0.0f};
    arc[e + 1] = arc[e] + l;
  }
  for (const auto& p : profile) rmax = std::max(rmax, p.first);
  float total = arc.back();
  float u_repeat = std::max(1.0f, std::round(2 * kPi * rmax / uv_size));
  auto smooth = [&](size_t e, size_t other) {
    float d = en[e].first * en[other].first + en[e].second * en[other].second;
    if (d < 0.766f) return en[e];
    float a = en[e].first + en[other].first, b = en[e].second + en[other].second;
    float l = std::sqrt(a * a + b * b);
    return std::pair{a / l, b / l};
  };
  for (size_t e = 0; e < edges; ++e) {
    std::pair<float, float> n0 = e > 0 ? smooth(e, e - 1) : en[e];
    std::pair<float, float> n1 = e + 1 < edges ? smooth(e, e + 1) : en[e];
    auto base = static_cast<uint16_t>(vertex_count());
    for (int ring = 0; ring < 2; ++ring) {
      const auto& p = profile[e + ring];
      const auto& n = ring ? n1 : n0;
      float v = (total - arc[e + ring]) / uv_size;
      for (int j = 0; j <= segments; ++j) {
        float t = 2 * kPi * static_cast<float>(j) / static_cast<float>(segments);
        float c = std::cos(t), s = std::sin(t);
        vertex({cx + p.first * c, cy + p.first * s, p.second}, {n.first * c, n.first * s, n.second},
               {u_repeat * static_cast<float>(j) / static_cast<float>(segments), v});
      }
    }
    auto row = static_cast<uint16_t>(segments + 1);
    // Going round (+j) is counter-clockwise seen from above and the edge
    // runs up the profile, so (lower j, lower j+1, upper j+1) faces out for
    // a rising edge; a falling edge (a cup's inside) faces in, as its
    // normal does.
    for (int j = 0; j < segments; ++j) {
      auto a = static_cast<uint16_t>(base + j), b = static_cast<uint16_t>(a + 1);
      auto c = static_cast<uint16_t>(b + row), d = static_cast<uint16_t>(a + row);
      triangle(a, b, c);
      triangle(a, c, d);
    }
  }
}

void MeshBuilder::cylinder(float cx, float cy, float z0, float z1, float radius, int segments, float uv_size) {
  lathe(cx, cy, {{0, z0}, {radius, z0}, {radius, z1}, {0, z1}}, segments, uv_size);
}

void MeshBuilder::arch_slab(float hw, float ht, float zs, float zt, float radius, int segments, float uv_size) {
  // Angles from pi (left) to 0 (right), with the two top corners of the
  // slab among them so that the outline is exact.
  std::vector<float> angles;
  for (int k = 0; k <= segments; ++k) angles.push_back(kPi * (1 - static_cast<float>(k) / static_cast<float>(segments)));
  angles.push_back(std::atan2(zt - zs, -hw));
  angles.push_back(std::atan2(zt - zs, hw));
  std::sort(angles.begin(), angles.end(), std::greater<>());
  angles.erase(std::unique(angles.begin(), angles.end(), [](float a, float b) { return std::abs(a - b) < 1e-5f; }),
               angles.end());
  auto inner = [&](float t) { return std::pair{radius * std::cos(t), zs + radius * std::sin(t)}; };
  auto outer = [&](float t) {
    float c = std::cos(t), s = std::sin(t);
    float reach = 1e9f;
    if (std::abs(c) > 1e-6f) reach = std::min(reach, hw / std::abs(c));
    if (s > 1e-6f) reach = std::min(reach, (zt - zs) / s);
    return std::pair{reach * c, zs + reach * s};
  };
  const FaceAxes front = kBoxFaces[2], back = kBoxFaces[3];
  for (size_t k = 0; k + 1 < angles.size(); ++k) {
    auto [ix0, iz0] = inner(angles[k]);
    auto [ix1, iz1] = inner(angles[k + 1]);
    auto [ox0, oz0] = outer(angles[k]);
    auto [ox1, oz1] = outer(angles[k + 1]);
    for (const FaceAxes* f : {&front, &back}) {
      float y = f->n.y * ht;
      Vec3 p[4] = {{ix0, y, iz0}, {ix1, y, iz1}, {ox1, y, oz1}, {ox0, y, oz0}};
      quad(p[0], p[1], p[2], p[3], f->n, project(p[0], *f, uv_size), project(p[1], *f, uv_size),
           project(p[2], *f, uv_size), project(p[3], *f, uv_size));
    }
  }
  // The soffit: smooth round the opening, facing its centre.
  float arc = 0;
  for (size_t k = 0; k + 1 < angles.size(); ++k) {
    float t0 = angles[k], t1 = angles[k + 1];
    float step = radius * (t0 - t1);
    Vec3 n0{-std::cos(t0), 0, -std::sin(t0)}, n1{-std::cos(t1), 0, -std::sin(t1)};
    auto [x0, z0] = inner(t0);
    auto [x1, z1] = inner(t1);
    uint16_t a = vertex({x0, -ht, z0}, n0, {arc / uv_size, -ht / uv_size});
    uint16_t b = vertex({x0, ht, z0}, n0, {arc / uv_size, ht / uv_size});
    uint16_t c = vertex({x1, ht, z1}, n1, {(arc + step) / uv_size, ht / uv_size});
    uint16_t d = vertex({x1, -ht, z1}, n1, {(arc + step) / uv_size, -ht / uv_size});
    Vec3 mid = (n0 + n1) * 0.5f;
    Vec3 pa{x0, -ht, z0}, pb{x0, ht, z0}, pc{x1, ht, z1}, pd{x1, -ht, z1};
    if (nif::dot(nif::cross(pc - pa, pd - pb), mid) >= 0) {
      triangle(a, b, c);
      triangle(a, c, d);
    } else {
      triangle(a, c, b);
      triangle(a, d, c);
    }
    arc += step;
  }
  // Top, ends, and the two bottom strips beside the opening.
  auto face = [&](const FaceAxes& f, Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
    quad(a, b, c, d, f.n, project(a, f, uv_size), project(b, f, uv_size), project(c, f, uv_size),
         project(d, f, uv_size));
  };
  face(kBoxFaces[4], {-hw, -ht, zt}, {hw, -ht, zt}, {hw, ht, zt}, {-hw, ht, zt});
  face(kBoxFaces[0], {hw, -ht, zs}, {hw, ht, zs}, {hw, ht, zt}, {hw, -ht, zt});
  face(kBoxFaces[1], {-hw, ht, zs}, {-hw, -ht, zs}, {-hw, -ht, zt}, {-hw, ht, zt});
  if (hw > radius) {
    face(kBoxFaces[5], {-hw, ht, zs}, {-radius, ht, zs}, {-radius, -ht, zs}, {-hw, -ht, zs});
    face(kBoxFaces[5], {radius, ht, zs}, {hw, ht, zs}, {hw, -ht, zs}, {radius, -ht, zs});
  }
}

void MeshBuilder::blob(Vec3 c, Vec3 radii, float amount, uint32_t seed, int rings, int segments, float uv_size) {
  auto base = static_cast<uint16_t>(vertex_count());
  int row = segments + 1;
  float rmax = std::max({radii.x, radii.y, radii.z});
  float u_repeat = std::max(1.0f, std::round(2 * kPi * rmax / uv_size));
  float v_repeat = std::max(1.0f, std::round(kPi * rmax / uv_size));
  Color4 tint = color_;
  for (int i = 0; i <= rings; ++i) {
    float phi = kPi * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j <= segments; ++j) {
      float theta = 2 * kPi * static_cast<float>(j) / static_cast<float>(segments);
      Vec3 dir{std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi)};
      // Periodic in j (period 4 over the ring) so that the seam closes; the
      // poles take one value for the whole ring.
      float nx = i == 0 || i == rings ? 0 : 4.0f * static_cast<float>(j) / static_cast<float>(segments);
      float n = fbm(nx, 3.0f * static_cast<float>(i) / static_cast<float>(rings), seed, 2, 4);
      float d = 1 + amount * (2 * n - 1);
      Vec3 p{c.x + dir.x * radii.x * d, c.y + dir.y * radii.y * d, c.z + dir.z * radii.z * d};
      // Darker underneath, as if the ground occluded it.
      float shade = 0.55f + 0.45f * (1 + std::cos(phi)) / 2;
      color_ = {tint.r * shade, tint.g * shade, tint.b * shade, tint.a};
      vertex(p, {0, 0, 0}, {u_repeat * static_cast<float>(j) / static_cast<float>(segments),
                            v_repeat * static_cast<float>(i) / static_cast<float>(rings)});
    }
  }
  color_ = tint;
  // Rows run from the top pole down and +j is counter-clockwise seen from
  // above, so (i, j), (i+1, j), (i+1, j+1) faces outwards.
  size_t first_tri = mesh_.triangles.size();
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      auto a = static_cast<uint16_t>(base + i * row + j), b = static_cast<uint16_t>(a + 1);
      auto d = static_cast<uint16_t>(a + row), e = static_cast<uint16_t>(d + 1);
      triangle(a, d, e);
      triangle(a, e, b);
    }
  // Face normals summed into the vertices; the seam's twin vertices and each
  // pole's ring are summed together so that the surface shades smoothly.
  std::vector<Vec3> acc(static_cast<size_t>((rings + 1) * row));
  for (size_t t = first_tri; t < mesh_.triangles.size(); ++t) {
    const nif::Triangle& tri = mesh_.triangles[t];
    Vec3 fa = mesh_.positions[tri.a], fb = mesh_.positions[tri.b], fc = mesh_.positions[tri.c];
    Vec3 fn = nif::cross(fb - fa, fc - fa);
    for (uint16_t v : {tri.a, tri.b, tri.c}) acc[v - base] = acc[v - base] + fn;
  }
  for (int i = 0; i <= rings; ++i) {
    Vec3 sum;
    if (i == 0 || i == rings) {
      for (int j = 0; j <= segments; ++j) sum = sum + acc[static_cast<size_t>(i * row + j)];
      for (int j = 0; j <= segments; ++j) acc[static_cast<size_t>(i * row + j)] = sum;
    } else {
      sum = acc[static_cast<size_t>(i * row)] + acc[static_cast<size_t>(i * row + segments)];
      acc[static_cast<size_t>(i * row)] = acc[static_cast<size_t>(i * row + segments)] = sum;
    }
  }
  for (size_t k = 0; k < acc.size(); ++k) mesh_.normals[base + k] = normalize(acc[k]);
}

void MeshBuilder::append(const nif::Mesh& other, const nif::Transform& t) {
  auto base = static_cast<uint16_t>(vertex_count());
  for (size_t i = 0; i < other.positions.size(); ++i) {
    Vec3 n = i < other.normals.size() ? t.apply_direction(other.normals[i]) : Vec3{0, 0, 1};
    TexCoord uv = other.uv_sets.empty() ? TexCoord{} : other.uv_sets[0][i];
    Color4 keep = color_;
    if (colors_ && i < other.colors.size()) color_ = other.colors[i];
    vertex(t.apply(other.positions[i]), n, uv);
    color_ = keep;
  }
  for (const nif::Triangle& tri : other.triangles)
    triangle(static_cast<uint16_t>(base + tri.a), static_cast<uint16_t>(base + tri.b),
             static_cast<uint16_t>(base + tri.c));
}

nif::Transform rotate_z(float radians, Vec3 translation) {
  nif::Transform t;
  t.rotation = nif::to_matrix(nif::axis_angle({0, 0, 1}, radians));
  t.translation = translation;
  return t;
}

nif::Transform translate(Vec3 t) {
  nif::Transform out;
  out.translation = t;
  return out;
}

}  // namespace lx::sample
