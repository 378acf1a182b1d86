// The exterior block: cells kExteriorMin..kExteriorMax on both axes, each a
// CELL (region kRegionId) with its LAND, holding rocks, trees, three huts, a
// dock on the southern shore and a few lights. Reference positions are world
// coordinates; each reference is in the cell whose square holds it.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/esm/cell.h"
#include "formats/esm/land.h"

namespace lx::sample {

struct ExteriorCell {
  esm::Cell cell;
  esm::Land land;
};

// By grid x, then y. `next_index` is the file's reference counter.
std::vector<ExteriorCell> make_exterior(uint32_t& next_index);

}  // namespace lx::sample
