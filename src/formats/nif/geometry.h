// Geometry: the shapes in the scene graph (NiTriShape, NiTriStrips,
// NiLines) and their vertex data blocks, plus NiScreenPolygon.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/nif/nodes.h"

namespace lx::nif {

class NiGeometryData;
class NiSkinInstance;

class NiGeometry : public NiAVObject {
 public:
  Ref<NiGeometryData> data;
  Ref<NiSkinInstance> skin_instance;
  LX_NIF_ABSTRACT(NiGeometry);
};

class NiTriBasedGeom : public NiGeometry {
 public:
  LX_NIF_ABSTRACT(NiTriBasedGeom);
};

class NiTriShape : public NiTriBasedGeom {
 public:
  LX_NIF_BLOCK(NiTriShape);
};
class NiTriStrips : public NiTriBasedGeom {
 public:
  LX_NIF_BLOCK(NiTriStrips);
};
class NiLines : public NiTriBasedGeom {
 public:
  LX_NIF_BLOCK(NiLines);
};

// Per-vertex arrays. num_vertices is stored once for all of them; an array
// is present when its 32-bit "has" flag is non-zero (exporters wrote 1 or
// 0xFFFFFFFF; the value is kept so the file writes back as it was read).
class NiGeometryData : public Block {
 public:
  uint16_t num_vertices = 0;
  uint32_t has_vertices = 0;
  std::vector<Vec3> vertices;
  uint32_t has_normals = 0;
  std::vector<Vec3> normals;
  Bound bound;
  uint32_t has_colors = 0;
  std::vector<Color4> colors;
  // nif.xml's "data flags": the low 6 bits count the UV sets.
  uint16_t uv_flags = 0;
  uint32_t has_uv = 0;
  std::vector<std::vector<TexCoord>> uv_sets;

  size_t uv_set_count() const { return uv_flags & 63; }
  // Sets num_vertices, the "has" flags and the UV count from the arrays, for
  // data built in code.
  void sync_counts();
  LX_NIF_ABSTRACT(NiGeometryData);
};

class NiTriBasedGeomData : public NiGeometryData {
 public:
  uint16_t num_triangles = 0;
  LX_NIF_ABSTRACT(NiTriBasedGeomData);
};

class NiTriShapeData : public NiTriBasedGeomData {
 public:
  // Stored beside num_triangles and always three times it in real files;
  // the triangle list is read by this count, as OpenMW does.
  uint32_t num_triangle_points = 0;
  std::vector<Triangle> triangles;
  // Vertices sharing a position (for normal smoothing).
  std::vector<std::vector<uint16_t>> match_groups;

  void sync_counts();
  LX_NIF_BLOCK(NiTriShapeData);
};

class NiTriShapeDynamicData : public NiTriShapeData {
 public:
  uint16_t active_vertices = 0, active_triangles = 0;
  LX_NIF_BLOCK(NiTriShapeDynamicData);
};

class NiTriStripsData : public NiTriBasedGeomData {
 public:
  std::vector<std::vector<uint16_t>> strips;

  // The strips as triangles: alternating winding, degenerate ones dropped.
  std::vector<Triangle> triangulate() const;
  LX_NIF_BLOCK(NiTriStripsData);
};

class NiLinesData : public NiGeometryData {
 public:
  // Per vertex: whether a line joins it to the next. One byte each, not
  // the 32-bit bool nif.xml suggests (all_types.nif's offsets say so).
  std::vector<uint8_t> connect;
  LX_NIF_BLOCK(NiLinesData);
};

// A screen-space polygon (old NiCamera overlays).
class NiScreenPolygon : public Block {
 public:
  std::vector<Vec3> vertices;
  uint32_t has_uv = 0;
  std::vector<TexCoord> uv;
  uint32_t has_colors = 0;
  std::vector<Color4> colors;
  std::vector<int32_t> property_states;
  LX_NIF_BLOCK(NiScreenPolygon);
};

}  // namespace lx::nif
