// Data sources to a merged world: the VFS, the load order merged into one
// tes3::World, and the encoding its text is in. With no sources at all, the
// sample data set (written on first use) stands in for a game install.
#pragma once

#include <filesystem>
#include <memory>

#include "core/encoding.h"
#include "engine/data_sources.h"
#include "tes3/world.h"
#include "vfs/vfs.h"

namespace lx::engine {

struct LoadedWorld {
  std::unique_ptr<vfs::Vfs> vfs;  // behind a pointer: the world and texture handles point at it
  std::unique_ptr<tes3::World> world;
  CodePage encoding = CodePage::Win1252;
  bool sample = false;  // the sample data set, because no source was named
};

// Where the sample data set lives: $LX_SAMPLE_DIR; else, for a program run
// from the build tree, the build folder's sample/; else the user's cache
// ($XDG_CACHE_HOME or ~/.cache, then lxengine/sample).
std::filesystem::path default_sample_dir();

// Loads what the sources name, or (none named) the sample data set from
// `sample_dir`, writing it there first when it is not there yet. Problems
// that leave the rest usable go to `diag`; a plugin that cannot be read is
// an error there and the others are merged without it.
LoadedWorld load_world(const DataSources& sources, Diagnostics& diag,
                       const std::filesystem::path& sample_dir = default_sample_dir());

}  // namespace lx::engine
