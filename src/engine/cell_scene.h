// A cell, or one model on its own, built into an engine-neutral scene from
// the data sources: what lx render, lx export and Python's world.scene()
// share. The scene's textures and models point into `library` and `lw`, so
// the three travel together.
#pragma once

#include <memory>
#include <string>

#include "engine/world_loader.h"
#include "scene/scene.h"
#include "tes3/cell_builder.h"
#include "tes3/model_view.h"
#include "tes3/models.h"

namespace lx::engine {

struct BuiltScene {
  LoadedWorld lw;
  std::unique_ptr<tes3::ModelLibrary> library;
  scene::Scene scene;
  bool model = false;              // one model on its own, not a cell
  tes3::BuildReport build;         // a cell: what could not be placed
  tes3::ModelViewReport model_view;  // a model: what could not be shown
  double load_ms = 0, build_ms = 0;  // data sources to world; world to scene
};

// `cell`: an interior's name (any case) or an exterior's "X,Y", in UTF-8;
// empty means the sample hall, which needs the sample data (no sources).
// Throws lx::Error when the cell does not exist.
tes3::CellSpec cell_spec_of(const std::string& cell, const LoadedWorld& lw);
BuiltScene build_cell_scene(const DataSources& sources, const std::string& cell, const tes3::BuildOptions& options,
                            Diagnostics& diag);

// `model`: a file on disk (its data folder, the one above meshes\, joins the
// sources last, so that its textures resolve as in a game) or a VFS path
// looked up in the sources. The model comes from the front with a viewer's
// light (tes3/model_view.h). A model that cannot be read is an error in
// `diag` and the placeholder box in the scene.
BuiltScene build_model_scene(const DataSources& sources, const std::string& model, float time, Diagnostics& diag);

}  // namespace lx::engine
