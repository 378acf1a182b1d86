// The content files in load order, merged as the game merges them
// (FORMATS.md 1.3-1.4):
//   - a later record of the same type and ID replaces the earlier one; a
//     record with DELE removes it;
//   - CELL records merge: the header from the latest file, references from
//     every file, keyed per cell by RefNum with each file's master index
//     mapped through that file's own MAST list to a load-order position; a
//     later block with the same key in the same cell replaces the earlier or,
//     with DELE, removes it; only MVRF takes a reference into another cell
//     (OpenMW's CellStore rules: see merge_cell);
//   - LAND is replaced whole per grid, and keeps the file that defined it so
//     that its VTEX indices resolve against that file's LTEX records.
//
// The World keeps the plugins (and so their mapped bytes) alive; everything
// it hands out points into them or is a decoded copy.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/encoding.h"
#include "formats/esm/cell.h"
#include "formats/esm/land.h"
#include "formats/esm/plugin.h"

namespace lx::vfs {
class Vfs;
}

namespace lx::tes3 {

// A reference's identity across files: the load-order position of the file
// that created it, and its object index there.
struct RefKey {
  uint32_t file = 0;
  uint32_t index = 0;
  auto operator<=>(const RefKey&) const = default;

  // `file` for a reference whose creating master is not loaded: above every
  // load-order position, one value per (file that names it, MAST number).
  static constexpr uint32_t kMissingMaster = 0x80000000u;
  static constexpr uint32_t missing_master(size_t file, uint8_t master) {
    return kMissingMaster | static_cast<uint32_t>(file << 8) | master;
  }
  bool from_missing_master() const { return file & kMissingMaster; }
  // For such a key: the file that names the master, and the MAST number (from 1).
  size_t naming_file() const { return (file & ~kMissingMaster) >> 8; }
  uint8_t master() const { return static_cast<uint8_t>(file & 0xFF); }
};

struct MergedRef {
  esm::CellRef ref;
  size_t file = 0;  // load-order position of the file that last wrote this block
  RefKey key;
};

struct MergedCell {
  esm::Cell header;  // from the latest file; its refs vector is left empty
  size_t header_file = 0;
  std::map<RefKey, MergedRef> refs;  // ordered, so that builds are deterministic
  // MVRF bookkeeping: references this cell's blocks moved elsewhere (later
  // blocks of them here are ignored), and references moved in (they win
  // over this cell's own blocks with the same key).
  std::set<RefKey> moved_away, leased;

  bool interior() const { return header.interior(); }
  // Interiors: their name. Exteriors: "name (x,y)", or "region (x,y)", or "(x,y)".
  std::string label() const;
};

struct Found {
  size_t file = 0;  // load-order position
  esm::RecordView record;
};

struct MergedLand {
  esm::Land land;
  size_t file = 0;
};

class World {
 public:
  // Merges plugins given in load order. Problems that leave the rest usable
  // (a reference to a master not in the load order) become warnings.
  static World merge(std::vector<esm::Plugin> plugins);
  // The VFS's content list, opened and merged; a plugin that cannot be read
  // is reported in errors() and the others are merged without it.
  static World load(const vfs::Vfs& vfs, CodePage encoding = CodePage::Win1252);

  World(World&&) noexcept = default;
  World& operator=(World&&) noexcept = default;

  const std::vector<esm::Plugin>& plugins() const { return *plugins_; }

  // The winning record of this type and ID (case-insensitive); nullopt when
  // absent or deleted.
  std::optional<Found> find(esm::FourCC type, std::string_view id) const;
  // The winning placeable record (STAT, LIGH, DOOR, ...) with this ID, any type.
  std::optional<Found> find_object(std::string_view id) const;

  const MergedCell* interior(std::string_view name) const;
  const MergedCell* exterior(int32_t x, int32_t y) const;
  // Every cell: interiors by name, then exteriors by grid.
  std::vector<const MergedCell*> cells() const;

  const MergedLand* land(int32_t x, int32_t y) const;
  // The texture file (LTEX DATA) for VTEX value v > 0 of a LAND from `file`;
  // nullopt when that file defines no such index.
  std::optional<std::string> land_texture(size_t file, uint16_t v) const;

  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::vector<std::string>& errors() const { return errors_; }
  // (plugin, master) for every MAST entry that names no file loaded before it.
  const std::vector<std::pair<std::string, std::string>>& missing_masters() const { return missing_masters_; }

 private:
  World() = default;
  void merge_records(size_t file);
  void merge_cell(size_t file, const esm::RecordView& r);
  RefKey ref_key(size_t file, const esm::RefNum& n);

  using Grid = std::pair<int32_t, int32_t>;
  struct CellKey {
    bool interior;
    std::string name;  // lower-case, interiors
    Grid grid;         // exteriors
    auto operator<=>(const CellKey&) const = default;
  };
  MergedCell& cell_for(const CellKey& k);
  static CellKey key_of(const esm::Cell& c);

  // Behind a pointer so that RecordViews stay valid when the World moves.
  std::unique_ptr<std::vector<esm::Plugin>> plugins_;
  std::vector<std::vector<int>> master_map_;  // per file: MAST index - 1 -> load-order position, -1 absent
  std::unordered_map<std::string, Found> records_;  // "TYPE:lowerid"
  std::unordered_map<std::string, Found> objects_;  // "lowerid" over placeable types
  std::map<CellKey, MergedCell> cells_;
  std::map<Grid, MergedLand> lands_;
  std::vector<std::unordered_map<uint32_t, std::string>> ltex_;  // per file: INTV -> DATA
  std::vector<std::string> warnings_;
  std::vector<std::string> errors_;
  std::vector<std::pair<std::string, std::string>> missing_masters_;
};

}  // namespace lx::tes3
