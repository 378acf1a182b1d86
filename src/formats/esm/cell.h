// CELL (FORMATS.md 1.4): header fields, then reference blocks, NAM0 between
// persistent and temporary references, and MVRF moves.
//
// Reading accepts any field order inside a block (the Construction Set's,
// and OpenMW's FRMR NAME DELE for a deleted reference). Writing puts
// persistent references first, NAM0 (the number of temporary ones) before
// the first temporary one, and each moved reference's MVRF and CNDT (or
// CNAM) right before its FRMR block.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "formats/esm/cellref.h"
#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

// CELL DATA flags.
namespace cell_flags {
constexpr uint32_t kInterior = 0x01;
constexpr uint32_t kHasWater = 0x02;
constexpr uint32_t kNoSleep = 0x04;
constexpr uint32_t kQuasiExterior = 0x80;  // sky and weather from RGNN (Tribunal and later)
}  // namespace cell_flags

// AMBI: colours as u32 0x00BBGGRR (bytes R, G, B, 0).
struct CellAmbient {
  uint32_t ambient = 0;
  uint32_t sunlight = 0;
  uint32_t fog = 0;
  float fog_density = 0;
  bool operator==(const CellAmbient&) const = default;
};

// An MVRF whose reference is not among this cell's blocks (tes3 notes that
// the CS always copies it; other tools may not). Kept so that nothing is lost.
struct MovedRef {
  RefNum ref_num;
  MoveTarget target;
  bool operator==(const MovedRef&) const = default;
};

struct Cell {
  static constexpr FourCC kType = "CELL";

  uint32_t record_flags = 0;
  std::string name;  // NAME: the ID of an interior; usually empty for an exterior
  uint32_t flags = 0;  // DATA
  int32_t grid_x = 0, grid_y = 0;  // DATA; meaningless for interiors
  std::string region;              // RGNN; empty when absent
  std::optional<uint32_t> map_color;  // NAM5, 0x00BBGGRR
  // WHGT, or INTV (an i32) in old files; may be NaN or inf ("no valid level").
  std::optional<float> water_height;
  bool water_height_as_int = false;  // it came from (and is written back as) INTV
  std::optional<CellAmbient> ambient;  // AMBI
  bool deleted = false;                // DELE
  std::optional<uint32_t> temporary_count;  // NAM0 as read; save() writes the real count
  std::vector<CellRef> refs;
  std::vector<MovedRef> unresolved_moves;

  bool interior() const { return flags & cell_flags::kInterior; }
  bool exterior() const { return !interior(); }

  // Throws FormatError naming the record and subrecord on a short field.
  // Unknown fields are skipped.
  static Cell load(const RecordView& r);
  void save(RecordWriter& w, RefOrder order = RefOrder::kConstructionSet) const;

  // Sorts references as tes3 writes them: persistent first; within each
  // group references of masters (by master, then index) before this file's
  // own (by index).
  void sort_refs();

  bool operator==(const Cell&) const = default;
};

}  // namespace lx::esm
