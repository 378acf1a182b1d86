// What the world commands (cells, scene, render) share: the data options,
// the VFS and the merged load order they give, and the sample data set as
// the default when no data option is given.
#pragma once

#include <filesystem>
#include <memory>

#include "core/encoding.h"
#include "lx/cli.h"
#include "lx/data_options.h"
#include "tes3/world.h"
#include "vfs/vfs.h"

namespace lx::cli {

struct LoadedWorld {
  std::unique_ptr<vfs::Vfs> vfs;  // behind a pointer: the world and texture handles point at it
  std::unique_ptr<tes3::World> world;
  CodePage encoding = CodePage::Win1252;
  bool sample = false;  // the default sample data set
};

// True when the user named no data at all.
bool no_data_options(const DataOptions& opts);

// The folder the default sample data set lives in (inside the build folder),
// written there by `lx sample` the first time it is needed.
std::filesystem::path default_sample_dir();

// Loads the data the options name, or the sample data set. Problems that
// leave the rest usable are printed as warnings and set ctx.status = 1.
LoadedWorld load_world(const DataOptions& opts, Context& ctx);

}  // namespace lx::cli
