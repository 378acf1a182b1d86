#include "formats/nif/geometry.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

template <class S>
void NiGeometry::fields(S& s) {
  NiAVObject::fields(s);
  s.ref(data);
  s.ref(skin_instance);
}
LX_NIF_INSTANTIATE(NiGeometry)

template <class S>
void NiTriShape::fields(S& s) {
  NiGeometry::fields(s);
  s.template expect<NiTriShapeData>(data);
}
LX_NIF_DEFINE(NiTriShape)

template <class S>
void NiTriStrips::fields(S& s) {
  NiGeometry::fields(s);
  s.template expect<NiTriStripsData>(data);
}
LX_NIF_DEFINE(NiTriStrips)

template <class S>
void NiLines::fields(S& s) {
  NiGeometry::fields(s);
  s.template expect<NiLinesData>(data);
}
LX_NIF_DEFINE(NiLines)

template <class S>
void NiGeometryData::fields(S& s) {
  s.u16(num_vertices);
  s.u32(has_vertices);
  if (has_vertices) s.pods(vertices, num_vertices);
  s.u32(has_normals);
  if (has_normals) s.pods(normals, num_vertices);
  s.pod(bound);
  s.u32(has_colors);
  if (has_colors) s.pods(colors, num_vertices);
  s.u16(uv_flags);
  s.u32(has_uv);
  if (has_uv) s.each(uv_sets, uv_set_count(), 0, [&](std::vector<TexCoord>& set) { s.pods(set, num_vertices); });
}
LX_NIF_INSTANTIATE(NiGeometryData)

void NiGeometryData::sync_counts() {
  num_vertices = NifOut::fit<uint16_t>(vertices.size(), "vertex array");
  has_vertices = !vertices.empty();
  has_normals = !normals.empty();
  has_colors = !colors.empty();
  if (uv_sets.size() > 63) throw FormatError(fmt::format("{} UV sets; at most 63 fit", uv_sets.size()));
  uv_flags = static_cast<uint16_t>((uv_flags & ~63u) | uv_sets.size());
  has_uv = !uv_sets.empty();
}

template <class S>
void NiTriBasedGeomData::fields(S& s) {
  NiGeometryData::fields(s);
  s.u16(num_triangles);
}

template <class S>
void NiTriShapeData::fields(S& s) {
  NiTriBasedGeomData::fields(s);
  s.u32(num_triangle_points);
  if (num_triangle_points % 3 != 0)
    throw FormatError(fmt::format("{} triangle points is not a multiple of 3", num_triangle_points));
  s.pods(triangles, num_triangle_points / 3);
  s.each(match_groups, u16_count, 2, [&](std::vector<uint16_t>& g) { s.pods(g, u16_count); });
}
LX_NIF_DEFINE(NiTriShapeData)

void NiTriShapeData::sync_counts() {
  NiGeometryData::sync_counts();
  num_triangles = NifOut::fit<uint16_t>(triangles.size(), "triangle array");
  num_triangle_points = static_cast<uint32_t>(triangles.size() * 3);
}

template <class S>
void NiTriShapeDynamicData::fields(S& s) {
  NiTriShapeData::fields(s);
  s.u16(active_vertices);
  s.u16(active_triangles);
}
LX_NIF_DEFINE(NiTriShapeDynamicData)

template <class S>
void NiTriStripsData::fields(S& s) {
  NiTriBasedGeomData::fields(s);
  uint16_t num_strips = count_of<uint16_t>(strips);
  s.u16(num_strips);
  // The lengths all come first, then the strips.
  std::vector<uint16_t> lengths;
  if constexpr (!S::kReading)
    for (const auto& strip : strips) lengths.push_back(count_of<uint16_t>(strip));
  s.pods(lengths, num_strips);
  size_t i = 0;
  s.each(strips, num_strips, 0, [&](std::vector<uint16_t>& strip) { s.pods(strip, lengths[i++]); });
}
LX_NIF_DEFINE(NiTriStripsData)

std::vector<Triangle> NiTriStripsData::triangulate() const {
  std::vector<Triangle> out;
  for (const auto& st : strips) {
    for (size_t k = 2; k < st.size(); ++k) {
      // Every other triangle of a strip is wound the other way; swapping
      // two corners keeps them all facing the same side.
      Triangle t = k % 2 == 0 ? Triangle{st[k - 2], st[k - 1], st[k]} : Triangle{st[k - 2], st[k], st[k - 1]};
      if (t.a == t.b || t.b == t.c || t.a == t.c) continue;
      out.push_back(t);
    }
  }
  return out;
}

template <class S>
void NiLinesData::fields(S& s) {
  NiGeometryData::fields(s);
  s.pods(connect, num_vertices);
}
LX_NIF_DEFINE(NiLinesData)

template <class S>
void NiScreenPolygon::fields(S& s) {
  uint16_t n = count_of<uint16_t>(vertices);
  s.u16(n);
  s.pods(vertices, n);
  s.u32(has_uv);
  if (has_uv) s.pods(uv, n);
  s.u32(has_colors);
  if (has_colors) s.pods(colors, n);
  s.pods(property_states, u32_count);
}
LX_NIF_DEFINE(NiScreenPolygon)

}  // namespace lx::nif
