// A content hash of everything building a square of exterior cells reads,
// for tools that skip work whose inputs did not change (lx map, lx batch):
// the cells' merged headers and references, the base record of every
// reference (its bytes as the winning plugin has them), the LAND records and
// their texture names, and the bytes of every model and texture the cells
// resolve to (tes3::check_content's lists, so the same rules as lx check).
// A file's bytes are hashed once per hasher, however many cells use it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/hash.h"
#include "tes3/models.h"
#include "tes3/world.h"

namespace lx::vfs {
class Vfs;
}

namespace lx::tes3 {

struct CellCheck;  // content_check.h

class InputHasher {
 public:
  InputHasher(const World& world, const vfs::Vfs& vfs, ModelLibrary& models)
      : world_(world), vfs_(vfs), models_(models) {}

  // The cells [x0, x1] x [y0, y1] (those that exist, and their LAND).
  std::string exterior(int32_t x0, int32_t y0, int32_t x1, int32_t y1);
  // One cell, interior or exterior, as tes3::build_cell with radius 0 reads
  // it; `check`, when given, receives what lx check says of the cell.
  std::string cell(const MergedCell& cell, CellCheck* check = nullptr);

 private:
  void add_cells(Hasher& h, const std::vector<const MergedCell*>& cells, CellCheck* first = nullptr);
  std::string file_hash(const std::string& path);  // "-" when the VFS has no such file

  const World& world_;
  const vfs::Vfs& vfs_;
  ModelLibrary& models_;
  std::map<std::string, std::string> files_;
};

}  // namespace lx::tes3
