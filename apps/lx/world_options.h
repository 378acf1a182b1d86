// --cell and --radius, shared by lx scene and lx render.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "engine/cell_scene.h"
#include "lx/world_loader.h"
#include "tes3/cell_builder.h"
#include "tes3/models.h"

namespace lx::cli {

struct CellOptions {
  std::string cell;  // empty: the sample hall (sample data only)
  tes3::BuildOptions build;
};

void add_cell_options(CLI::App* cmd, CellOptions& o, bool optional_cell);
// The cell to build; with the sample data and no --cell, its hall.
tes3::CellSpec cell_spec(const CellOptions& o, const LoadedWorld& lw);

// Warnings for what a build could not find (models, textures) and its own
// warnings; lx scene and lx render print them alike (cmd_scene.cpp).
void report_missing(const tes3::BuildReport& report, Context& ctx);
// What a build could not place: models, textures and records, as JSON entries.
nlohmann::json missing_json(const tes3::BuildReport& report, CodePage cp);
// lx scene's summary of a built cell (counts, bounds, "missing" entries).
nlohmann::json scene_summary(const scene::Scene& s, const tes3::BuildReport& report, CodePage cp);

// A cell (or, with `model` set, one model as a model viewer shows it) built
// into a scene by the engine (src/engine/cell_scene.h): what lx render and
// lx export share, with missing_json's entries. `command` names the command
// in errors. Warnings are printed (report_missing) and set ctx.status = 1.
struct BuiltScene : engine::BuiltScene {
  nlohmann::json missing = nlohmann::json::array();
};
BuiltScene build_scene(const DataOptions& data, const CellOptions& cell, const std::string& model, float time,
                       Context& ctx, const char* command);

}  // namespace lx::cli
