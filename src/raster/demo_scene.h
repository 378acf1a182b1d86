// A generated hall for benchmarks and for trying the viewer without game
// data: a floor of tiles, wall pieces and crates (150 instances in all, like
// a modular Morrowind interior), lit by any number of point lights of
// realistic radius (128..256) spread over the floor on a jittered grid.
// Textures are procedural and come from demo_decoder().
#pragma once

#include <cstdint>

#include "scene/scene.h"
#include "scene/texture_data.h"

namespace lx::raster {

struct DemoHallOptions {
  int lights = 8;
  float size = 8192.0f;  // floor side, world units (one exterior cell)
  int floor_tiles = 10;  // per side
  int wall_pieces = 5;   // per side
  int crates = 30;
  uint32_t seed = 1;
};

scene::Scene demo_hall(const DemoHallOptions& options = {});
// Decodes the hall's textures (RGBA8, one level: renderers build the mips).
scene::TextureDecoder demo_decoder();

}  // namespace lx::raster
