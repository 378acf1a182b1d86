// A reference placed in a cell: one FRMR block inside a CELL record
// (FORMATS.md 1.4). Cell reads and writes the blocks; this file holds what
// one block is.
#pragma once

#include <array>
#include <bit>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

// FRMR's packed u32: (master << 24) | index.
struct RefNum {
  static constexpr uint32_t kMaxIndex = 0xFFFFFF;
  uint32_t index = 0;  // object index, unique within the file that created the reference
  uint8_t master = 0;  // 0: this file created it; m >= 1: the m-th MAST of this file's header

  static constexpr RefNum unpack(uint32_t packed) {
    return {packed & kMaxIndex, static_cast<uint8_t>(packed >> 24)};
  }
  // Throws RefusedError when index does not fit in 24 bits.
  uint32_t pack() const;
  // A reference this file creates: master 0, or (as OpenMW reads it) a
  // master number past the end of the file's own MAST list.
  bool is_local(size_t master_count) const { return master == 0 || master > master_count; }

  constexpr bool operator==(const RefNum&) const = default;
  // Master first, then index: the order tes3 sorts references in.
  constexpr auto operator<=>(const RefNum& o) const {
    if (auto c = master <=> o.master; c != 0) return c;
    return index <=> o.index;
  }
};

// Position and rotation (radians, XYZ), as DATA and DODT store them.
struct Transform {
  std::array<float, 3> pos{};
  std::array<float, 3> rot{};
  bool operator==(const Transform&) const = default;
};

// Where MVRF sends a reference: an exterior grid (CNDT) or, per UESP, an
// interior by name (CNAM; OpenMW does not support that form).
struct MoveTarget {
  bool interior = false;
  int32_t grid_x = 0, grid_y = 0;  // when !interior
  std::string cell;                // when interior
  bool operator==(const MoveTarget&) const = default;
};

// How a deleted reference is written: the Construction Set keeps every field
// and DATA after DELE; OpenMW writes FRMR, NAME, DELE and stops.
enum class RefOrder { kConstructionSet, kOpenMw };

struct CellRef {
  RefNum ref_num;                      // FRMR
  std::string id;                      // NAME: the base object, any placeable type
  std::optional<uint8_t> blocked;      // UNAM
  std::optional<float> scale;          // XSCL; absent means 1
  std::string owner;                   // ANAM (NPC); empty when absent
  std::string global;                  // BNAM: global variable for ownership
  std::string faction;                 // CNAM: owner faction
  std::optional<int32_t> faction_rank; // INDX
  std::string soul;                    // XSOL: creature in a soul gem
  std::optional<float> charge;         // XCHG: enchantment charge left
  std::optional<int32_t> health;       // INTV: health or uses left (see light_time)
  std::optional<int32_t> count;        // NAM9: stack size or gold value
  std::optional<Transform> door_dest;  // DODT
  std::string door_dest_cell;          // DNAM: interior destination; empty means exterior
  std::optional<int32_t> lock_level;   // FLTV
  std::string key;                     // KNAM
  std::string trap;                    // TNAM: trap spell
  bool deleted = false;                // DELE
  Transform pos;                       // DATA: world space (exterior) or cell space (interior)
  // Placed before NAM0 in its cell (NAM0 separates persistent references
  // from temporary ones; a cell without NAM0 holds only persistent ones).
  bool persistent = false;
  // Set when an MVRF in this cell moves this reference elsewhere: the cell
  // builder shows it in the target cell instead.
  std::optional<MoveTarget> moved;

  float effective_scale() const { return scale.value_or(1.0f); }
  // For a light, INTV is the time left as an f32.
  std::optional<float> light_time() const {
    if (!health) return std::nullopt;
    return std::bit_cast<float>(*health);
  }

  // Reads one field of the block (anything after FRMR); false when the tag
  // is not a reference field (the caller skips it).
  bool read_field(const Subrecord& s);
  // Writes FRMR and the fields, in the Construction Set's order.
  void save(RecordWriter& w, RefOrder order = RefOrder::kConstructionSet) const;

  bool operator==(const CellRef&) const = default;
};

}  // namespace lx::esm
