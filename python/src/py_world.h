// The objects Vfs, World, Scene and render() share. Ownership runs one way:
// a Scene holds its World's state (the VFS its texture handles read from, the
// model cache its meshes came from), a Vfs handed out by a World holds the
// same state, so any of them keeps what it points into alive.
#pragma once

#include <memory>

#include "engine/cell_scene.h"
#include "engine/data_sources.h"
#include "engine/world_loader.h"
#include "py_common.h"
#include "scene/scene.h"
#include "tes3/cell_builder.h"
#include "tes3/models.h"

namespace lx::python {

struct WorldState {
  engine::LoadedWorld lw;  // lw.world is null for a Vfs made on its own
  engine::Diagnostics diag;
  std::unique_ptr<tes3::ModelLibrary> models;  // parsed models, kept across scenes
};
using WorldPtr = std::shared_ptr<WorldState>;

struct PyVfs {
  WorldPtr state;
  const vfs::Vfs& vfs() const { return *state->lw.vfs; }
  CodePage cp() const { return state->lw.encoding; }
};

struct PyScene {
  WorldPtr state;
  scene::Scene scene;
  tes3::BuildReport report;
};

// The keyword arguments Vfs() and World() take, as engine::DataSources.
engine::DataSources data_sources(const std::vector<std::filesystem::path>& data,
                                 const std::vector<std::string>& archives, const std::vector<std::string>& content,
                                 const std::optional<std::filesystem::path>& openmw_cfg,
                                 const std::optional<std::filesystem::path>& morrowind_ini,
                                 const std::optional<std::string>& encoding);

// Python's warnings.warn(RuntimeWarning) for each error in `diag`: a plugin or
// archive that could not be read leaves the rest usable, so it is not an
// exception, but it should not pass in silence either.
void warn_errors(const engine::Diagnostics& diag);

}  // namespace lx::python
