// The two interiors: the hall (kHallRefs references, kHallLights lights: more
// lights than an 8-slot shader holds) and the cellar (kCellarLights lights).
// Interior coordinates are the cell's own: floor at z = 0, centred on the
// origin, +Y north.
#pragma once

#include <cstdint>

#include "formats/esm/cell.h"

namespace lx::sample {

struct Hall {
  esm::Cell cell;
  // References the patch deletes or replaces (indices in the master).
  uint32_t crate_to_delete = 0;
  uint32_t torch_to_delete = 0;
  uint32_t rug = 0;
};

// `next_index` is the file's reference counter (advanced).
Hall make_hall(uint32_t& next_index);
esm::Cell make_cellar(uint32_t& next_index);

}  // namespace lx::sample
