// What the world commands (cells, scene, render, map, ...) share: the data
// options to a merged world through the engine layer (src/engine), with its
// warnings and errors printed, and the sample data set as the default when
// no data option is given.
#pragma once

#include "engine/world_loader.h"
#include "lx/cli.h"
#include "lx/data_options.h"

namespace lx::cli {

using engine::LoadedWorld;

// Problems that leave the rest usable are printed as warnings and errors;
// errors set ctx.status = 1.
LoadedWorld load_world(const DataOptions& opts, Context& ctx);

}  // namespace lx::cli
