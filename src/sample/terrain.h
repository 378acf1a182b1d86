// The exterior's terrain: one height function over the world, sampled by
// every LAND at its vertices, so that neighbouring cells share their edges
// exactly. Hills inland (north), a shore sloping below sea level (z = 0) to
// the south, so that the block has water.
#pragma once

#include <cstdint>

#include "formats/esm/land.h"

namespace lx::sample {

// Terrain height in world units at world (x, y), a multiple of 8 (one VHGT
// step) so that LAND stores it exactly.
float terrain_height(float x, float y);
// The shore line: the y where land meets the sea at this x (approximately;
// heights cross 0 a little south of it).
float shore_y(float x);
// |gradient| of the height (rise per unit run), from neighbouring vertices.
float terrain_slope(float x, float y);

// LAND for cell (gx, gy): heights, normals from the heights, vertex colours,
// world-map heights and VTEX (values are LTEX index + 1: see
// land_texture_records()), all flags valid.
esm::Land make_land(int gx, int gy);

}  // namespace lx::sample
