// lxsample_patch.esp: the plugin that loads after lxsample.esm and changes
// it (what it does is listed at the top of sample.h).
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "formats/esm/cell.h"
#include "sample/interiors.h"
#include "sample/sample.h"

namespace lx::sample {

struct Patch {
  std::vector<uint8_t> bytes;
  std::map<esm::FourCC, size_t> records;
  PatchManifest effects;
  esm::Cell hall;  // the hall's CELL as the patch writes it
};

// `master_size` is lxsample.esm's size in bytes (for MAST/DATA).
Patch make_patch(const Hall& hall, uint64_t master_size);

// The references of `master` (a cell of lxsample.esm) once `patch` (the
// same cell in a plugin whose MAST 1 is lxsample.esm) is loaded on top, as
// the game merges them: by RefNum, the later block replacing the earlier,
// DELE removing it.
std::vector<esm::CellRef> merge_refs(const esm::Cell& master, const esm::Cell& patch);

}  // namespace lx::sample
