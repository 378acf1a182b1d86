// LAND (FORMATS.md 1.7): one exterior cell's terrain. Heights are stored as
// a base offset and per-vertex i8 deltas; textures as a swizzled 16x16 grid.
// This decoder turns both into plain row-major grids (index y * 65 + x, x
// east, y north, row 0 the southern edge) and back.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

constexpr int kLandSide = 65;                         // vertices per side
constexpr size_t kLandVertices = 65 * 65;             // 4225
constexpr int kLandTextureSide = 16;                  // texture tiles per side
constexpr size_t kLandTextures = 16 * 16;             // 256
constexpr float kLandHeightScale = 8.0f;              // world units per height step
constexpr float kLandCellSize = 8192.0f;              // world units per cell side
constexpr float kLandDefaultHeight = -2048.0f;        // terrain height where no LAND exists

// LAND DATA flags as the Construction Set writes them. Readers go by which
// subrecords are present instead (see Land::heights_valid).
namespace land_flags {
constexpr uint32_t kHeights = 0x1;   // VNML, VHGT and WNAM are valid
constexpr uint32_t kColors = 0x2;    // VCLR is valid
constexpr uint32_t kTextures = 0x4;  // VTEX is valid
}  // namespace land_flags

// VHGT as stored.
struct LandHeights {
  float offset = 0;                        // base, in height steps
  std::array<int8_t, kLandVertices> deltas{};
  std::array<uint8_t, 3> padding{};        // kept so that a rewrite is exact

  // Absolute heights in world units (8 per step), row-major.
  std::array<float, kLandVertices> decode() const;
  // Heights in world units to offset and deltas, rounding to whole steps.
  // A delta outside the i8 range is clamped and the rest carried to the next
  // vertex, so errors never accumulate along a row. `offset` defaults to the
  // first vertex's height; give the stored one to reproduce a file exactly.
  static LandHeights encode(std::span<const float, kLandVertices> world);
  static LandHeights encode(std::span<const float, kLandVertices> world, float offset);

  bool operator==(const LandHeights&) const = default;
};

// VTEX's storage order to a row-major grid [y * 16 + x] and back.
std::array<uint16_t, kLandTextures> vtex_to_grid(std::span<const uint16_t, kLandTextures> stored);
std::array<uint16_t, kLandTextures> grid_to_vtex(std::span<const uint16_t, kLandTextures> grid);

// The 9x9 world-map heights (WNAM) derived from world heights as OpenMW
// regenerates them: every ⌊k·64/9⌋-th vertex, /128 above zero, /16 below.
std::array<int8_t, 81> world_map_heights(std::span<const float, kLandVertices> world);

struct Land {
  static constexpr FourCC kType = "LAND";

  uint32_t record_flags = 0;
  int32_t grid_x = 0, grid_y = 0;  // INTV
  uint32_t flags = 0;              // DATA (land_flags)
  bool deleted = false;
  std::optional<LandHeights> heights;  // VHGT
  std::vector<int8_t> normals;         // VNML: 65 * 65 * (x, y, z), or empty
  std::vector<int8_t> world_map;       // WNAM: 9 * 9, or empty
  std::vector<uint8_t> colors;         // VCLR: 65 * 65 * (R, G, B), or empty
  // VTEX, unswizzled: [y * 16 + x]; 0 is the default texture, v > 0 the LTEX
  // whose INTV is v - 1 in the same plugin.
  std::optional<std::array<uint16_t, kLandTextures>> textures;

  // The fields to use: those present, whatever DATA says. OpenMW's
  // Land::load (components/esm3/loadland.cpp) sets its data types from the
  // subrecords it finds and keeps DATA only to write it back, and files from
  // OpenMW-CS carry DATA = 0 with every subrecord present. `flags` is kept
  // for the same reason here: so that save() reproduces the record.
  bool heights_valid() const { return heights.has_value(); }
  bool colors_valid() const { return colors.size() == kLandVertices * 3; }
  bool textures_valid() const { return textures.has_value(); }

  // Throws FormatError when a known field is shorter than its fixed size.
  static Land load(const RecordView& r);
  void save(RecordWriter& w) const;

  bool operator==(const Land&) const = default;
};

}  // namespace lx::esm
